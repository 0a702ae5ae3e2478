"""Lists read a page at a time: sweeps and a sweep's trials by id, after the last id of
the previous page (keyset pages: a page costs the same wherever it starts, and a trial
finishing meanwhile neither repeats nor skips a row)."""

from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager
from dataclasses import dataclass
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from service.errors import NotFound
from service.store import queue
from service.store.models import Config, Sweep, SweepConfig, SweepTrial, Trial, as_utc


@dataclass(frozen=True)
class Page:
    items: list[Any]
    next: int | None  # the last id of this page when more may follow


def get_sweep(session: Session, sweep_id: int) -> Sweep:
    sweep = session.get(Sweep, sweep_id)
    if sweep is None:
        raise NotFound(f"sweep {sweep_id} not found")
    return sweep


def sweep_fields(sweep: Sweep, counts: dict[str, int]) -> dict[str, Any]:
    """A sweep as the API shows it (``GET /sweeps/{id}``): its status derived from ``counts``,
    its ``progress``."""
    return {"id": sweep.id, "name": sweep.name, "status": queue.derive_status(sweep.status, counts),
            "spec": sweep.spec, "progress": counts, "created_at": as_utc(sweep.created_at),
            "finished_at": as_utc(sweep.finished_at)}


def sweep_view(session: Session, sweep: Sweep) -> dict[str, Any]:
    return sweep_fields(sweep, queue.progress(session=session, sweep_id=sweep.id))


def sweep_page(*, session: Session, after: int, limit: int) -> Page:
    """Sweeps with an id above ``after``, each as ``sweep_fields``."""
    sweeps = list(session.scalars(select(Sweep).where(Sweep.id > after).order_by(Sweep.id).limit(limit + 1)))
    shown = sweeps[:limit]
    counts = queue.progress_of(session=session, sweep_ids=[s.id for s in shown]) if shown else {}
    return Page([sweep_fields(s, counts[s.id]) for s in shown], shown[-1].id if len(sweeps) > limit else None)


def trial_page(*, session: Session, sweep_id: int, after: int, limit: int, status: str | None = None) -> Page:
    """A sweep's trials with an id above ``after`` (and ``status``, if given), each as
    ``(trial, params)``."""
    query = (select(Trial, Config.params).join(SweepTrial, SweepTrial.trial_id == Trial.id)
             .join(Config, Config.id == Trial.config_id)
             .where(SweepTrial.sweep_id == sweep_id, Trial.id > after))
    if status is not None:
        query = query.where(Trial.status == status)
    rows = session.execute(query.order_by(Trial.id).limit(limit + 1)).tuples().all()
    shown = list(rows[:limit])
    return Page(shown, shown[-1][0].id if len(rows) > limit else None)


def trial_fields(t: Trial, params: dict[str, Any]) -> dict[str, Any]:
    """A trial as the API shows it (``GET /sweeps/{id}/trials``)."""
    return {"trial_id": t.id, "config_id": t.config_id, "params": params, "seed": t.seed, "status": t.status,
            "attempts": t.attempts, "total_return": t.total_return, "events": t.events, "seconds": t.seconds,
            "cpu_seconds": t.cpu_seconds,
            "node_id": t.node_id, "error": t.error}


def sweep_params(*, session: Session, sweep_id: int) -> dict[int, dict[str, Any]]:
    """Every configuration of the sweep: its id and resolved parameters."""
    return dict(session.execute(
        select(Config.id, Config.params).join(SweepConfig, SweepConfig.config_id == Config.id)
        .where(SweepConfig.sweep_id == sweep_id)).tuples().all())


def trial_rows(*, session: Session, sweep_id: int, after: int, limit: int) -> list[Trial]:
    """A page of the sweep's trials without their parameters (the CSV export joins them)."""
    return list(session.scalars(
        select(Trial).join(SweepTrial, SweepTrial.trial_id == Trial.id)
        .where(SweepTrial.sweep_id == sweep_id, Trial.id > after).order_by(Trial.id).limit(limit)))


def all_trials(read: Callable[[], AbstractContextManager[Session]], sweep_id: int,
               page: int = 1000) -> Iterator[Trial]:
    """Every trial of the sweep, a page per short read transaction (``read``: ``Store.read``),
    so a long export holds no transaction open and keeps no more than a page in memory."""
    after = 0
    while True:
        with read() as session:
            rows = trial_rows(session=session, sweep_id=sweep_id, after=after, limit=page)
        yield from rows
        if len(rows) < page:
            return
        after = rows[-1].id
