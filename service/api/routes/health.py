"""Liveness: the service answers and its database too."""

from fastapi import APIRouter
from sqlalchemy import text

from service.api.deps import SessionDep
from service.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/health", response_model=Health)
def health(session: SessionDep) -> Health:
    session.execute(text("SELECT 1"))
    return Health(status="ok", database=session.get_bind().dialect.name)
