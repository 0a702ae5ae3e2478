"""Every error as one JSON body, ``{"detail": "...", "errors": [...]}``, and the OpenAPI
declaration of each status a route can answer with it."""

import re
from collections.abc import Mapping
from typing import Any

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from service.api.schemas import ErrorBody
from service.errors import STATUS_ERRORS, ServiceError, Unavailable
from service.store.engine import DATABASE_ERRORS

# what every route can answer: a bad token, a database that is away, a bug
COMMON = (401, 500, 503)


def error_responses(*statuses: int) -> dict[int | str, dict[str, Any]]:
    """The ``responses`` of a route: these statuses and the common ones, each with the error body."""
    return {status: {"model": ErrorBody, "description": STATUS_ERRORS[status]}
            for status in sorted({*statuses, *COMMON})}


def error_response(status: int, detail: str, errors: list[dict[str, Any]] | None = None,
                   headers: Mapping[str, str] | None = None) -> JSONResponse:
    body = ErrorBody.model_validate({"detail": detail, "errors": errors or []})
    return JSONResponse(status_code=status, content=body.model_dump(mode="json"), headers=headers)


def database_error(exc: Exception) -> Unavailable:
    """A database that cannot answer now (down, restarting, locked by another writer, out of
    connections) is a 503 that names what happened, never a 500 or a hang."""
    text = str(getattr(exc, "orig", None) or exc).strip().splitlines()[0][:300]
    if "locked" in text or "busy" in text:
        return Unavailable(f"the database is busy (another writer holds it): {text}; nothing was changed, "
                           "try again")
    return Unavailable(f"the database is unreachable: {text}; nothing was changed, try again")


def allowed_methods(app: FastAPI, request: Request, exc: StarletteHTTPException) -> list[str]:
    """Every method the request's path takes, by the OpenAPI document's paths (Starlette names
    only the first matching route's, where GET and POST of one path are two routes)."""
    methods = {m.strip() for m in (exc.headers or {}).get("Allow", "").split(",") if m.strip()}
    for template, operations in app.openapi()["paths"].items():
        if re.fullmatch(re.sub(r"\\{[^/]+?\\}", "[^/]+", re.escape(template)), request.url.path):
            methods |= {m.upper() for m in operations}
    return sorted(methods)


def _validation_detail(errors: list[dict[str, Any]]) -> str:
    first: dict[str, Any] = errors[0] if errors else {"loc": (), "msg": "invalid request"}
    if first.get("type") == "json_invalid":
        context: dict[str, Any] = first.get("ctx") or {}
        return f"malformed JSON in the request body: {context.get('error', first.get('msg'))}"
    where = ".".join(str(p) for p in first.get("loc", ()) if p != "body") or "body"
    return f"{where}: {first.get('msg')}" if where != "body" else str(first.get("msg"))


def install_handlers(app: FastAPI) -> None:
    @app.exception_handler(RequestValidationError)
    async def _validation(_: Request, exc: RequestValidationError) -> JSONResponse:
        # pydantic's "Value error, " says nothing a reader needs
        errors = [{**e, "msg": str(e.get("msg", "")).removeprefix("Value error, ")} for e in exc.errors()]
        items = [{"loc": [p if isinstance(p, int) else str(p) for p in e.get("loc", ())],
                  "msg": e["msg"], "type": str(e.get("type", ""))} for e in errors]
        return error_response(422, _validation_detail(errors), jsonable_encoder(items))

    @app.exception_handler(ServiceError)
    async def _service(_: Request, exc: ServiceError) -> JSONResponse:
        headers = {"WWW-Authenticate": "Bearer"} if exc.status_code == 401 else None
        return error_response(exc.status_code, exc.detail, exc.errors, headers)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        # Starlette's own: 404 for an unknown path, 405 for a method the path does not take
        if exc.status_code == 405:
            allowed = allowed_methods(app, request, exc)
            return error_response(405, f"{request.method} is not allowed on {request.url.path}; "
                                       f"allowed: {', '.join(allowed)}", headers={"Allow": ", ".join(allowed)})
        return error_response(exc.status_code, str(exc.detail), headers=exc.headers)

    for cls in DATABASE_ERRORS:
        @app.exception_handler(cls)
        async def _database(_: Request, exc: Exception) -> JSONResponse:
            error = database_error(exc)
            return error_response(error.status_code, error.detail, headers={"Retry-After": "5"})

    @app.exception_handler(Exception)
    async def _unexpected(_: Request, exc: Exception) -> JSONResponse:
        return error_response(500, f"internal error: {type(exc).__name__}")
