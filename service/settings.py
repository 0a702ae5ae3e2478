"""The one place configuration is read: environment variables with defaults."""

from functools import lru_cache

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict


class Settings(BaseSettings):
    """Settings of a process; every field is read from ``MLSWEEP_<NAME>`` (e.g. ``MLSWEEP_DB``)."""

    model_config = SettingsConfigDict(env_prefix="MLSWEEP_", extra="ignore")

    db: str = Field("sqlite:///mlsweep.db", description="SQLAlchemy URL of the results database")
    lease_seconds: float = Field(60.0, gt=0, description="a claimed trial returns to pending after this")
    max_trials: int = Field(200_000, gt=0, description="the most trials one sweep may have")
    max_table_configs: int = Field(500, gt=1, description="the most configurations a whole significance "
                                   "table is computed for (124,750 pairs); past it, ask for ?top= or ?configs=")
    bootstrap_reps: int = Field(2000, ge=100, le=100_000, description="resamples behind every bootstrap "
                                "interval the service answers (intervals, improvement, profiles, sensitivity)")
    db_pool_size: int = Field(10, gt=0, description="database connections the API keeps (as many again "
                              "when busy)")
    db_busy_seconds: float = Field(5.0, gt=0, description="SQLite: how long an API write waits for another "
                                   "writer before it answers 503")
    api_token: str | None = Field(None, description="if set, every write needs 'Authorization: Bearer <token>'")
    token_for_reads: bool = Field(False, description="with api_token: reads need the token too")


@lru_cache
def get_settings() -> Settings:
    return Settings()
