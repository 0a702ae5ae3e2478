"""The FastAPI application: routers, error handlers, database set-up on start."""

from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager

from fastapi import FastAPI

from service.api.routes import health, sweeps
from service.db.engine import make_engine, make_sessionmaker
from service.db.migrate import upgrade
from service.errors import install_handlers
from service.settings import Settings, get_settings


def create_app(settings: Settings | None = None, on_start: Callable[[FastAPI], None] | None = None,
               on_stop: Callable[[FastAPI], None] | None = None) -> FastAPI:
    """The app; ``on_start``/``on_stop`` run the dispatcher beside it (``mlsweep serve``)."""
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        upgrade(settings.db)
        app.state.engine = make_engine(settings.db, settings.db_pool_size)
        app.state.sessions = make_sessionmaker(app.state.engine)
        if on_start:
            on_start(app)
        try:
            yield
        finally:
            if on_stop:
                on_stop(app)
            app.state.engine.dispose()

    app = FastAPI(title="mlsweep", version="0.1.0", lifespan=lifespan,
                  description="Sweeps of multilevel-action RL experiments: submit, run on Ray, query results.")
    app.state.settings = settings
    install_handlers(app)
    app.include_router(health.router)
    app.include_router(sweeps.router)
    return app
