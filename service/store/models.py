"""SQLAlchemy 2 models of sweeps, configurations and trials (design §5, §8).

A *configuration* is one fully resolved point of a grid (env, algorithm, every
parameter, steps, curve points), identified by a content hash; a *trial* is a
configuration with one seed, stored once: ``(config_id, seed)`` is unique, so a
sweep that overlaps earlier work (the same grid with more seeds, say) reuses the
finished trials.  A sweep links to its trials through ``sweep_trial``.  Trials and their
memberships carry no foreign keys (migration 0006): only ``enqueue_sweep`` writes them, with
their parents, and nothing is ever deleted.
"""

from datetime import UTC, datetime
from enum import StrEnum
from typing import Any

from sqlalchemy import (
    JSON,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    LargeBinary,
    MetaData,
    String,
    Text,
    UniqueConstraint,
    text,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship

NAMING = {
    "ix": "ix_%(column_0_label)s",
    "uq": "uq_%(table_name)s_%(column_0_name)s",
    "ck": "ck_%(table_name)s_%(constraint_name)s",
    "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
    "pk": "pk_%(table_name)s",
}


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING)


class SweepStatus(StrEnum):
    pending = "pending"
    running = "running"
    done = "done"
    failed = "failed"
    cancelled = "cancelled"


class TrialStatus(StrEnum):
    pending = "pending"
    running = "running"
    done = "done"
    failed = "failed"
    cancelled = "cancelled"


Timestamp = DateTime(timezone=True)


def utcnow() -> datetime:
    return datetime.now(UTC)


def as_utc(moment: datetime | None) -> datetime | None:
    """A stored time as UTC: SQLite gives back the naive UTC that was written."""
    return moment.replace(tzinfo=UTC) if moment is not None and moment.tzinfo is None else moment


class Sweep(Base):
    __tablename__ = "sweep"

    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    spec: Mapped[dict[str, Any]] = mapped_column(JSON)  # as submitted
    status: Mapped[str] = mapped_column(String(16), default=SweepStatus.pending, index=True)
    created_at: Mapped[datetime] = mapped_column(Timestamp, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(Timestamp, default=utcnow, onupdate=utcnow)
    finished_at: Mapped[datetime | None] = mapped_column(Timestamp)

    configs: Mapped[list["SweepConfig"]] = relationship(back_populates="sweep", order_by="SweepConfig.position")


class Config(Base):
    __tablename__ = "config"

    id: Mapped[int] = mapped_column(primary_key=True)
    hash: Mapped[str] = mapped_column(String(64), unique=True)
    env: Mapped[str] = mapped_column(String(32))
    algorithm: Mapped[str] = mapped_column(String(32))
    params: Mapped[dict[str, Any]] = mapped_column(JSON)  # the full resolved parameters
    steps: Mapped[int] = mapped_column(Integer)
    curve_points: Mapped[int] = mapped_column(Integer)
    results_version: Mapped[int] = mapped_column(Integer, server_default="1")  # core.RESULTS_VERSION


class SweepConfig(Base):
    """A configuration of a sweep, in the order of the sweep's grid."""

    __tablename__ = "sweep_config"

    sweep_id: Mapped[int] = mapped_column(ForeignKey("sweep.id", ondelete="CASCADE"), primary_key=True)
    config_id: Mapped[int] = mapped_column(ForeignKey("config.id"), primary_key=True)
    position: Mapped[int] = mapped_column(Integer)

    sweep: Mapped[Sweep] = relationship(back_populates="configs")
    config: Mapped[Config] = relationship()


class Trial(Base):
    __tablename__ = "trial"
    __table_args__ = (
        UniqueConstraint("config_id", "seed", name="uq_trial_config_id_seed"),
        Index("ix_trial_status_id", "status", "id"),
        # what a claim reads, oldest first (migration 0006)
        Index("ix_trial_pending", "id", postgresql_where=text("status = 'pending'"),
              sqlite_where=text("status = 'pending'")),
    )

    id: Mapped[int] = mapped_column(primary_key=True)
    config_id: Mapped[int] = mapped_column()  # config.id, unchecked (migration 0006)
    seed: Mapped[int] = mapped_column(Integer)
    status: Mapped[str] = mapped_column(String(16), default=TrialStatus.pending)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    worker: Mapped[str | None] = mapped_column(String(200))
    node_id: Mapped[str | None] = mapped_column(String(200))
    lease_expires_at: Mapped[datetime | None] = mapped_column(Timestamp)
    started_at: Mapped[datetime | None] = mapped_column(Timestamp)
    finished_at: Mapped[datetime | None] = mapped_column(Timestamp)
    total_return: Mapped[float | None] = mapped_column(Float)
    events: Mapped[int | None] = mapped_column(Integer)
    seconds: Mapped[float | None] = mapped_column(Float)  # wall time of its steps
    cpu_seconds: Mapped[float | None] = mapped_column(Float)  # their CPU time (none before revision 0004)
    curve: Mapped[bytes | None] = mapped_column(LargeBinary)  # float64 little-endian, one per point
    error: Mapped[str | None] = mapped_column(Text)

    config: Mapped[Config] = relationship(primaryjoin="foreign(Trial.config_id) == Config.id")


class SweepTrial(Base):
    __tablename__ = "sweep_trial"

    # sweep.id and trial.id, unchecked (migration 0006: a million key checks were 40 % of an enqueue)
    sweep_id: Mapped[int] = mapped_column(primary_key=True)
    trial_id: Mapped[int] = mapped_column(primary_key=True, index=True)
