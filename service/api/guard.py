"""The request body's hygiene, before any route sees it: at most ``MAX_BODY`` bytes (413),
JSON only (415), valid UTF-8, no NaN or Infinity (not JSON numbers), no nesting deeper than
``MAX_DEPTH`` (422) -- each a clear error body, and nothing stored."""

import json
import math
from typing import Any

from starlette.datastructures import Headers
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.errors import error_response
from service.errors import PayloadTooLarge, ServiceError, Unprocessable, UnsupportedMediaType

MAX_BODY = 1 << 20  # 1 MiB: the largest sensible spec is a few kB
MAX_DEPTH = 32  # a spec is four levels deep (spec, grid, axis, value)
BODY_METHODS = ("POST", "PUT", "PATCH")


def _reject_constant(name: str) -> Any:
    raise Unprocessable(f"{name} is not a JSON number: send numbers that are finite")


def _finite_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise Unprocessable(f"{text} is beyond the largest JSON number this service reads (not finite)")
    return value


def _depth(value: Any) -> int:
    """How deeply arrays and objects nest (iteratively: a deep document is the case at hand)."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        v, d = stack.pop()
        if isinstance(v, dict | list):
            deepest = max(deepest, d)
            stack.extend((c, d + 1) for c in (v.values() if isinstance(v, dict) else v))
    return deepest


def check_json(body: bytes) -> None:
    """Raise Unprocessable unless ``body`` is UTF-8 JSON of finite numbers nested at most MAX_DEPTH."""
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as e:
        raise Unprocessable(f"the request body is not valid UTF-8 (byte {e.start}: {e.reason})") from None
    try:
        value = json.loads(text, parse_constant=_reject_constant, parse_float=_finite_float)
    except json.JSONDecodeError as e:
        raise Unprocessable(f"malformed JSON in the request body: {e}") from None
    except RecursionError:
        raise Unprocessable(f"the JSON is nested deeper than {MAX_DEPTH} levels") from None
    if _depth(value) > MAX_DEPTH:
        raise Unprocessable(f"the JSON is nested deeper than {MAX_DEPTH} levels")


def _is_json(content_type: str) -> bool:
    media = content_type.split(";")[0].strip().lower()
    return media == "application/json" or (media.startswith("application/") and media.endswith("+json"))


class BodyGuard:
    """ASGI middleware: reads a request's body (up to the limit), checks it, then hands it on."""

    def __init__(self, app: ASGIApp, max_body: int = MAX_BODY) -> None:
        self.app = app
        self.max_body = max_body

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] not in BODY_METHODS:
            await self.app(scope, receive, send)
            return
        try:
            body = await self._read(Headers(scope=scope), receive)
        except ServiceError as e:
            await error_response(e.status_code, e.detail, e.errors)(scope, receive, send)
            return
        replayed = False

        async def replay() -> Message:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()  # after the body: the disconnect, when it comes

        await self.app(scope, replay, send)

    async def _read(self, headers: Headers, receive: Receive) -> bytes:
        length = headers.get("content-length")
        if length is not None and length.isdigit() and int(length) > self.max_body:
            raise PayloadTooLarge(f"the request body is {int(length):,} bytes; the limit is {self.max_body:,}")
        chunks, size = [], 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                break
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_body:
                raise PayloadTooLarge(f"the request body is over the limit of {self.max_body:,} bytes")
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        if body:
            content_type = headers.get("content-type", "")
            if not _is_json(content_type):
                raise UnsupportedMediaType(f"the request body must be JSON (Content-Type: application/json), "
                                       f"not {content_type or 'unnamed'}")
            check_json(body)
        return body
