"""The FastAPI application: routers, error handlers, the body guard, the store on start."""

from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager

from fastapi import FastAPI

from service.api.errors import install_handlers
from service.api.guard import BodyGuard
from service.api.routes import dashboard, docs, envs, estimates, health, sweeps
from service.settings import Settings, get_settings
from service.store.aggregates import AggregateCache
from service.store.engine import Store
from service.store.migrate import upgrade


def create_app(settings: Settings | None = None, on_start: Callable[[FastAPI], None] | None = None,
               on_stop: Callable[[FastAPI], None] | None = None) -> FastAPI:
    """The app; ``on_start``/``on_stop`` run the dispatcher beside it (``mlsweep serve``)."""
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        upgrade(settings.db)
        app.state.store = Store.open(settings.db, settings.db_pool_size, settings.db_busy_seconds)
        app.state.aggregates = AggregateCache()
        if on_start:
            on_start(app)
        try:
            yield
        finally:
            if on_stop:
                on_stop(app)
            app.state.store.close()

    # /docs and /openapi.json are routes of ours, so that they follow the read rule
    app = FastAPI(title="mlsweep", version="0.1.0", lifespan=lifespan, openapi_url=None, docs_url=None,
                  redoc_url=None,
                  description="Sweeps of multilevel-action RL experiments: submit, run on Ray, query results. "
                  "Every error answers with one body, {\"detail\": \"...\", \"errors\": [...]}.")
    app.state.settings = settings
    install_handlers(app)
    app.add_middleware(BodyGuard)
    app.include_router(health.router)
    app.include_router(sweeps.router)
    app.include_router(estimates.router)
    app.include_router(envs.router)
    app.include_router(docs.router)
    app.include_router(dashboard.router)
    return app
