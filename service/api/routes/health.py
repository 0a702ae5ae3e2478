"""Liveness: the service answers and its database too (503 when the database does not); and
which requests need the API token, so that a client (the dashboard) asks for it before it is refused."""

from fastapi import APIRouter, Request
from sqlalchemy import text
from sqlalchemy.orm import Session

from service.api.deps import SettingsDep, reading
from service.api.errors import error_responses
from service.api.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/health", response_model=Health, responses=error_responses())
async def health(request: Request, settings: SettingsDep) -> Health:
    def check(session: Session) -> Health:
        session.execute(text("SELECT 1"))
        writes = settings.api_token is not None
        return Health(status="ok", database=session.get_bind().dialect.name, token_for_writes=writes,
                      token_for_reads=writes and settings.token_for_reads,
                      max_table_configs=settings.max_table_configs)

    return await reading(request, check)
