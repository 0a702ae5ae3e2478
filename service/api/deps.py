"""Request dependencies: the store, a read-only session per request, validated ids, tokens."""

import secrets
from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends, Path, Query, Request
from sqlalchemy.orm import Session

from service.db.engine import Store
from service.db.models import Sweep
from service.errors import NotFound, Unauthorized
from service.settings import Settings

MAX_ID = 2**62
MAX_PAGE = 10_000


def get_store(request: Request) -> Store:
    store: Store = request.app.state.store
    return store


def read_session(request: Request) -> Iterator[Session]:
    """A read-only transaction: a GET never writes (SQLite: it takes no lock)."""
    with get_store(request).read() as session:
        yield session


def get_settings_dep(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


StoreDep = Annotated[Store, Depends(get_store)]
ReadSession = Annotated[Session, Depends(read_session)]
SettingsDep = Annotated[Settings, Depends(get_settings_dep)]
SweepId = Annotated[int, Path(ge=1, le=MAX_ID, description="a sweep's id")]
Limit = Annotated[int, Query(ge=1, le=MAX_PAGE, description="the most items of this page")]
After = Annotated[int, Query(ge=0, le=MAX_ID, description="the last id of the previous page (its `next`)")]


def valid_sweep(session: ReadSession, sweep_id: SweepId) -> Sweep:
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
