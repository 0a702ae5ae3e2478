"""Liveness: the service answers and its database too (503 when the database does not)."""

from fastapi import APIRouter
from sqlalchemy import text

from service.api.deps import ReadSession
from service.api.errors import error_responses
from service.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/health", response_model=Health, responses=error_responses())
def health(session: ReadSession) -> Health:
    session.execute(text("SELECT 1"))
    return Health(status="ok", database=session.get_bind().dialect.name)
