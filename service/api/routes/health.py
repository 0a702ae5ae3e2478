"""Liveness: the service answers and its database too (503 when the database does not)."""

from fastapi import APIRouter, Request
from sqlalchemy import text
from sqlalchemy.orm import Session

from service.api.deps import reading
from service.api.errors import error_responses
from service.api.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/health", response_model=Health, responses=error_responses())
async def health(request: Request) -> Health:
    def check(session: Session) -> Health:
        session.execute(text("SELECT 1"))
        return Health(status="ok", database=session.get_bind().dialect.name)

    return await reading(request, check)
