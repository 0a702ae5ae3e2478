"""Request dependencies: a database session per request, validated ids."""

from collections.abc import Iterator
from typing import Annotated

import secrets

from fastapi import Depends, Path, Request
from sqlalchemy.orm import Session

from service.db.models import Sweep
from service.errors import NotFound, Unauthorized
from service.settings import Settings


def get_session(request: Request) -> Iterator[Session]:
    with request.app.state.sessions() as session, session.begin():
        yield session


def get_settings_dep(request: Request) -> Settings:
    return request.app.state.settings  # type: ignore[no-any-return]


SessionDep = Annotated[Session, Depends(get_session)]
SettingsDep = Annotated[Settings, Depends(get_settings_dep)]


def valid_sweep(session: SessionDep, sweep_id: Annotated[int, Path(ge=1, le=2**62)]) -> Sweep:
    sweep = session.get(Sweep, sweep_id)
    if sweep is None:
        raise NotFound(f"sweep {sweep_id} not found")
    return sweep


SweepDep = Annotated[Sweep, Depends(valid_sweep)]


def _check_token(request: Request, settings: Settings) -> None:
    if not settings.api_token:
        return
    given = request.headers.get("authorization", "")
    scheme, _, token = given.partition(" ")
    if scheme.lower() != "bearer" or not secrets.compare_digest(token.encode(), settings.api_token.encode()):
        raise Unauthorized("this service needs an API token: send 'Authorization: Bearer <token>'")


def require_write_token(request: Request, settings: SettingsDep) -> None:
    """Writes need MLSWEEP_API_TOKEN when it is set."""
    _check_token(request, settings)


def require_read_token(request: Request, settings: SettingsDep) -> None:
    """Reads need it too when MLSWEEP_TOKEN_FOR_READS is set."""
    if settings.token_for_reads:
        _check_token(request, settings)


WriteAuth = Depends(require_write_token)
ReadAuth = Depends(require_read_token)
