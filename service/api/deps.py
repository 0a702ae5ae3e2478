"""What a request needs: its database work in one trip to the thread pool, validated ids, tokens.

A route's database work runs in one call, ``reading`` or ``writing``, that takes a
connection, uses it and gives it back inside one thread. A session held by a dependency
across the route's other thread-pool calls would keep its connection while waiting for a
thread; with every thread waiting for a connection, the service stalls as a whole (what 50
concurrent readers did to it). The dependencies here are coroutines: none of them blocks.
"""

import secrets
from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import Annotated, Any, Literal, TypeVar

import anyio
from fastapi import Depends, Path, Query, Request
from sqlalchemy.orm import Session

from service.api.errors import error_responses
from service.errors import Unauthorized
from service.settings import Settings
from service.store.aggregates import AggregateCache
from service.store.engine import Store
from service.store.pages import get_sweep

MAX_ID = 2**62
MAX_PAGE = 10_000
T = TypeVar("T")


async def _in_transaction(transaction: Callable[[], AbstractContextManager[Session]],
                          work: Callable[[Session], T]) -> T:
    def run() -> T:
        with transaction() as session:
            return work(session)

    return await anyio.to_thread.run_sync(run)


async def reading(request: Request, work: Callable[[Session], T]) -> T:
    """``work(session)`` in a read-only transaction (a GET never writes; SQLite: no lock)."""
    return await _in_transaction(request.app.state.store.read, work)


async def writing(request: Request, work: Callable[[Session], T]) -> T:
    """``work(session)`` in a transaction that commits when it returns."""
    return await _in_transaction(request.app.state.store.write, work)


async def get_store(request: Request) -> Store:
    store: Store = request.app.state.store
    return store


async def get_cache(request: Request) -> AggregateCache:
    cache: AggregateCache = request.app.state.aggregates
    return cache


async def get_settings_dep(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


StoreDep = Annotated[Store, Depends(get_store)]
CacheDep = Annotated[AggregateCache, Depends(get_cache)]
SettingsDep = Annotated[Settings, Depends(get_settings_dep)]
SweepId = Annotated[int, Path(ge=1, le=MAX_ID, description="a sweep's id")]
Limit = Annotated[int, Query(ge=1, le=MAX_PAGE, description="the most items of this page")]
After = Annotated[int, Query(ge=0, le=MAX_ID, description="the last id of the previous page (its `next`)")]
CONFIG_IDS = r"^[1-9]\d{0,17}(,[1-9]\d{0,17})*$"
ConfigIds = Annotated[str | None, Query(
    pattern=CONFIG_IDS, max_length=4000,
    description="only these configurations of the sweep (ids, comma-separated): a large sweep's whole answer "
    "is big (curves) or grows with the square of its configurations (significance)")]
SomeConfigIds = Annotated[str, Query(pattern=CONFIG_IDS, max_length=4000,
                                     description="configurations of the sweep (ids, comma-separated)")]
SweepIds = Annotated[str, Query(pattern=CONFIG_IDS, max_length=4000, description="sweeps (ids, comma-separated)")]
Level = Annotated[float, Query(gt=0, lt=1, description="confidence level of the bootstrap intervals, e.g. 0.95")]
Estimator = Literal["mean", "iqm"]
Method = Literal["percentile", "bca"]
PROFILE_POINTS = 101  # thresholds of a performance profile unless asked otherwise
READ = error_responses(422)
READ_ONE = error_responses(404, 422)


def id_set(ids: str | None) -> tuple[int, ...] | None:
    """Comma-separated ids (a query parameter), sorted, each once."""
    return tuple(sorted({int(i) for i in ids.split(",")})) if ids else None


def aggregate(cache: AggregateCache, key: tuple[Any, ...], sweep_ids: tuple[int, ...],
              compute: Callable[[Session], Any]) -> Callable[[Session], Any]:
    """The work of an aggregate's route: the sweeps exist, then the cached or computed value."""
    def work(session: Session) -> Any:
        for sid in sweep_ids:
            get_sweep(session, sid)
        return cache.get(session, key, sweep_ids, lambda: compute(session))

    return work


def _check_token(request: Request, settings: Settings) -> None:
    if not settings.api_token:
        return
    given = request.headers.get("authorization", "")
    scheme, _, token = given.partition(" ")
    if scheme.lower() != "bearer" or not secrets.compare_digest(token.encode(), settings.api_token.encode()):
        raise Unauthorized("this service needs an API token: send 'Authorization: Bearer <token>'")


async def require_write_token(request: Request, settings: SettingsDep) -> None:
    """Writes need MLSWEEP_API_TOKEN when it is set."""
    _check_token(request, settings)


async def require_read_token(request: Request, settings: SettingsDep) -> None:
    """Reads need it too when MLSWEEP_TOKEN_FOR_READS is set."""
    if settings.token_for_reads:
        _check_token(request, settings)


WriteAuth = Depends(require_write_token)
ReadAuth = Depends(require_read_token)
