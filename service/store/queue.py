"""The trial queue: enqueue a sweep in bulk, claim trials atomically, record results
idempotently, lease expiry, cancellation.

Every function takes the session (its transaction is the caller's) as a keyword.
Claims lock rows with ``FOR UPDATE SKIP LOCKED`` on PostgreSQL; on SQLite every
transaction is ``BEGIN IMMEDIATE`` (``service.store.engine``), so one writer at a time.
"""

import math
from collections.abc import Sequence
from datetime import datetime, timedelta
from operator import itemgetter
from typing import Any, cast

import numpy as np
from sqlalchemy import (
    CursorResult,
    Result,
    Table,
    and_,
    bindparam,
    exists,
    func,
    insert,
    literal,
    select,
    text,
    true,
    union_all,
    update,
)
from sqlalchemy.dialects import postgresql, sqlite
from sqlalchemy.orm import Session, aliased

from core.trial import RESULTS_VERSION, TrialResult
from service.errors import NotFound
from service.store.claims import ClaimedTrial
from service.store.models import Config, Sweep, SweepConfig, SweepStatus, SweepTrial, Trial, TrialStatus, utcnow
from service.store.specs import ExpandedConfig

CHUNK = 5000
SEED_CHUNK = 400
ANALYZE_AFTER = 50_000  # trials enqueued at once after which PostgreSQL's statistics are renewed

_TRIALS = cast(Table, Trial.__table__)


def _changed(result: Result[Any]) -> int:
    """How many rows an UPDATE changed."""
    return cast(CursorResult[Any], result).rowcount


def _insert(session: Session, model: type) -> Any:
    dialect = session.get_bind().dialect.name
    return (postgresql.insert(model) if dialect == "postgresql" else sqlite.insert(model))


def enqueue_sweep(
    *, session: Session, name: str, spec: dict[str, Any], configs: Sequence[ExpandedConfig], seeds: Sequence[int]
) -> Sweep:
    """Store a sweep (``spec``: as submitted) and queue its trials; trials that exist already
    (any earlier sweep's) are reused, and failed or cancelled ones go back to pending."""
    sweep = Sweep(name=name, spec=spec, status=SweepStatus.pending)
    session.add(sweep)
    session.flush()
    config_rows = [{"hash": c.hash, "env": c.env, "algorithm": c.algorithm, "params": c.params,
                    "steps": c.steps, "curve_points": c.curve_points, "results_version": c.results_version}
                   for c in configs]
    for i in range(0, len(config_rows), CHUNK):
        session.execute(_insert(session, Config).on_conflict_do_nothing(index_elements=["hash"]),
                        config_rows[i : i + CHUNK])
    ids: dict[str, int] = {}
    hashes = [c.hash for c in configs]
    for i in range(0, len(hashes), CHUNK):
        chunk = hashes[i : i + CHUNK]
        ids.update(session.execute(select(Config.hash, Config.id).where(Config.hash.in_(chunk))).tuples().all())
    config_ids = [ids[h] for h in hashes]
    session.execute(insert(SweepConfig), [{"sweep_id": sweep.id, "config_id": cid, "position": p}
                                          for p, cid in enumerate(config_ids)])
    # every (configuration, seed) made by the database itself, SEED_CHUNK seeds a statement (SQLite
    # joins at most 500 selects in one union): rows sent one by one took 48 s for a million on PostgreSQL.
    # In grid order, so that a configuration's trials lie together: a claim (oldest first) reads a
    # few configurations and pages, not one of each per trial
    for i in range(0, len(seeds), SEED_CHUNK):
        some = union_all(*(select(literal(s).label("seed")) for s in seeds[i : i + SEED_CHUNK])).cte("seeds")
        pairs = (select(SweepConfig.config_id, some.c.seed, literal(TrialStatus.pending.value), literal(0))
                 .select_from(SweepConfig).join(some, true())  # every configuration with every seed
                 .where(SweepConfig.sweep_id == sweep.id).order_by(SweepConfig.position, some.c.seed))
        session.execute(_insert(session, Trial).from_select(["config_id", "seed", "status", "attempts"], pairs)
                        .on_conflict_do_nothing(index_elements=["config_id", "seed"]))
    seed_filter = _seed_filter(seeds)
    members = (select(literal(sweep.id), Trial.id)
               .join(SweepConfig, and_(SweepConfig.config_id == Trial.config_id, SweepConfig.sweep_id == sweep.id))
               .where(seed_filter))
    session.execute(insert(SweepTrial).from_select(["sweep_id", "trial_id"], members))
    in_sweep = select(SweepTrial.trial_id).where(SweepTrial.sweep_id == sweep.id)
    session.execute(update(Trial)
                    .where(Trial.id.in_(in_sweep), Trial.status.in_([TrialStatus.failed, TrialStatus.cancelled]))
                    .values(status=TrialStatus.pending, error=None, worker=None, lease_expires_at=None))
    if session.get_bind().dialect.name == "postgresql" and len(configs) * len(seeds) >= ANALYZE_AFTER:
        # the planner's row counts, now: with a table it believes near empty it claims by sorting
        # every pending trial (1.2 s a claim at a million) instead of walking the pending index --
        # the configurations' table too: believing it a few dozen rows, it starts the claim's join
        # from there (300 ms a claim with 3,000 configurations of 100 seeds)
        session.execute(text("ANALYZE trial, sweep_trial, config"))
    refresh_sweep_status(session=session, sweep_id=sweep.id)
    return sweep


def _seed_filter(seeds: Sequence[int]) -> Any:
    if list(seeds) == list(range(len(seeds))):
        return Trial.seed < len(seeds)
    return Trial.seed.in_(list(seeds))


# one statement object, built once: building it for every claim (and its cache key) cost more
# than SQLite took to run it
_CLAIMABLE = (select(_TRIALS.c.id).join(Config, Config.id == _TRIALS.c.config_id)
              .where(_TRIALS.c.status == TrialStatus.pending, Config.results_version == bindparam("c_version"))
              .order_by(_TRIALS.c.id).limit(bindparam("c_limit")).with_for_update(of=_TRIALS, skip_locked=True))
_CLAIM = (update(_TRIALS).where(_TRIALS.c.id.in_(_CLAIMABLE.scalar_subquery()))
          .values(status=TrialStatus.running, worker=bindparam("c_worker"), attempts=_TRIALS.c.attempts + 1,
                  started_at=bindparam("c_now"), lease_expires_at=bindparam("c_until"), error=None)
          .returning(_TRIALS.c.id, _TRIALS.c.config_id, _TRIALS.c.seed))

_CLAIMED_CONFIGS = (select(Config.id, Config.env, Config.algorithm, Config.params, Config.steps, Config.curve_points)
                    .where(Config.id.in_(bindparam("ids", expanding=True))))


def claim_pending_trials(
    *, session: Session, worker: str, limit: int, lease_seconds: float, now: datetime | None = None
) -> list[ClaimedTrial]:
    """Mark up to ``limit`` pending trials running for ``worker``, oldest first, atomically.

    Only trials of this code's ``RESULTS_VERSION``: a worker of another version would store
    numbers that the configuration's hash does not stand for. On PostgreSQL the caller's
    transaction then commits without waiting for the disk: claim in a transaction of its own.
    """
    now = now or utcnow()
    # on the table, not the ORM: its bookkeeping of the updated rows was a third of a claim's time
    connection = session.connection()
    if connection.dialect.name == "postgresql":
        # a claim lost with the server's last moments is harmless (its trials are pending again,
        # and a result is stored whatever the status): no wait for the disk, a third of a claim
        connection.exec_driver_sql("SET LOCAL synchronous_commit = off")
    claimed = connection.execute(_CLAIM, {
        "c_version": RESULTS_VERSION, "c_limit": limit, "c_worker": worker, "c_now": now,
        "c_until": now + timedelta(seconds=lease_seconds)}).tuples().all()
    if not claimed:
        return []
    configs = {config_id: rest for config_id, *rest in connection.execute(
        _CLAIMED_CONFIGS, {"ids": list({config_id for _, config_id, _ in claimed})}).tuples()}
    # by the id alone: SQLAlchemy's rows compare in Python, and sorting 500 of them took 2.3 ms
    return [ClaimedTrial(trial_id, config_id, seed, *configs[config_id])
            for trial_id, config_id, seed in sorted(claimed, key=itemgetter(0))]


def renew_lease(*, session: Session, trial_ids: Sequence[int], worker: str, lease_seconds: float) -> int:
    """Extend the lease of trials this worker still holds; returns how many it holds."""
    result = session.execute(
        update(Trial).where(Trial.id.in_(list(trial_ids)), Trial.worker == worker,
                            Trial.status == TrialStatus.running)
        .values(lease_expires_at=utcnow() + timedelta(seconds=lease_seconds)))
    return _changed(result)


def requeue_expired(*, session: Session, now: datetime | None = None, every_lease: bool = False) -> int:
    """Trials whose lease ran out (their dispatcher died) go back to pending; with
    ``every_lease`` all running trials do (the database's only dispatcher is starting)."""
    running = Trial.status == TrialStatus.running
    condition = running if every_lease else and_(running, Trial.lease_expires_at < (now or utcnow()))
    result = session.execute(update(Trial).where(condition)
                             .values(status=TrialStatus.pending, worker=None, lease_expires_at=None))
    return _changed(result)


def record_result(
    *, session: Session, trial_id: int, result: TrialResult, node_id: str | None = None
) -> bool:
    """Store a finished trial; a second report of a done trial changes nothing (returns False)."""
    return record_results(session=session, results=[(trial_id, result, node_id)]) == 1


_RECORD = (update(_TRIALS).where(_TRIALS.c.id == bindparam("trial_id"), _TRIALS.c.status != TrialStatus.done)
           .values(status=TrialStatus.done, total_return=bindparam("r_return"), events=bindparam("r_events"),
                   seconds=bindparam("r_seconds"), cpu_seconds=bindparam("r_cpu"), curve=bindparam("r_curve"),
                   finished_at=bindparam("r_at"),
                   lease_expires_at=None, error=None, node_id=bindparam("r_node")))


def record_results(*, session: Session, results: Sequence[tuple[int, TrialResult, str | None]]) -> int:
    """Store finished trials (id, result, node) in one statement executed for all of them (the
    ORM's per-row UPDATE was most of a dispatcher's time on tiny trials); a trial already done
    is left as it is; a diverged run's non-finite return is stored as none, alike in every database.
    How many were stored (a driver may count an executemany loosely: exact for one)."""
    if not results:
        return 0
    now = utcnow()
    rows = [{"trial_id": tid, "r_return": r.total_return if math.isfinite(r.total_return) else None,
             "r_events": r.events, "r_seconds": r.seconds, "r_cpu": r.cpu_seconds,
             "r_curve": np.asarray(r.curve, dtype="<f8").tobytes(),
             "r_at": now, "r_node": node}
            for tid, r, node in results]
    return _changed(session.connection().execute(_RECORD, rows))


def record_failure(*, session: Session, trial_id: int, error: str) -> bool:
    """Mark a running trial failed with its error message (a done trial stays done)."""
    failed = session.execute(
        update(Trial).where(Trial.id == trial_id, Trial.status == TrialStatus.running)
        .values(status=TrialStatus.failed, error=error[:10_000], finished_at=utcnow(), lease_expires_at=None))
    return _changed(failed) == 1


ACTIVE = (SweepStatus.pending, SweepStatus.running)


def cancel_sweep(*, session: Session, sweep_id: int) -> int:
    """Cancel a sweep: its pending trials that no other active sweep needs are never started.

    Returns how many trials were cancelled; running trials finish and are kept.
    """
    other = aliased(SweepTrial)
    needed_elsewhere = exists(
        select(other.trial_id).join(Sweep, Sweep.id == other.sweep_id)
        .where(other.trial_id == Trial.id, other.sweep_id != sweep_id, Sweep.status.in_(ACTIVE)))
    in_sweep = select(SweepTrial.trial_id).where(SweepTrial.sweep_id == sweep_id)
    cancelled = session.execute(
        update(Trial).where(Trial.id.in_(in_sweep), Trial.status == TrialStatus.pending, ~needed_elsewhere)
        .values(status=TrialStatus.cancelled))
    session.execute(update(Sweep).where(Sweep.id == sweep_id)
                    .values(status=SweepStatus.cancelled, finished_at=utcnow()))
    return _changed(cancelled)


def progress(*, session: Session, sweep_id: int) -> dict[str, int]:
    """Trials of a sweep by status, the total, and the pending ones that this version's
    workers do not claim (of another ``RESULTS_VERSION``: submitted before an upgrade, say)."""
    return progress_of(session=session, sweep_ids=[sweep_id])[sweep_id]


def progress_of(*, session: Session, sweep_ids: Sequence[int]) -> dict[int, dict[str, int]]:
    """``progress`` of several sweeps in one query (a page of the sweep list)."""
    rows = session.execute(
        select(SweepTrial.sweep_id, Trial.status, func.count()).join(Trial, SweepTrial.trial_id == Trial.id)
        .where(SweepTrial.sweep_id.in_(list(sweep_ids)))
        .group_by(SweepTrial.sweep_id, Trial.status)).tuples().all()
    # apart, and only when any configuration is of another version (the configurations are few, the
    # trials many): joining every trial to its configuration doubled the cost of a large sweep's progress
    stale = Config.results_version != RESULTS_VERSION
    other = session.execute(
        select(SweepTrial.sweep_id, func.count())
        .join(Trial, SweepTrial.trial_id == Trial.id).join(Config, Config.id == Trial.config_id)
        .where(Trial.status == TrialStatus.pending, stale, SweepTrial.sweep_id.in_(list(sweep_ids)))
        .group_by(SweepTrial.sweep_id)).tuples().all() if session.scalar(select(exists().where(stale))) else []
    out = {sid: {s.value: 0 for s in TrialStatus} | {"pending_other_version": 0} for sid in sweep_ids}
    for sid, status, n in rows:
        out[sid][status] += int(n)
    for sid, n in other:
        out[sid]["pending_other_version"] = int(n)
    for counts in out.values():
        counts["total"] = sum(counts[s.value] for s in TrialStatus)
    return out


def derive_status(stored: str, p: dict[str, int]) -> SweepStatus:
    """A sweep's status from its trials' ``progress`` (a cancelled sweep stays cancelled)."""
    if stored == SweepStatus.cancelled:
        return SweepStatus.cancelled
    if p["pending"] == 0 and p["running"] == 0:
        return SweepStatus.failed if p["failed"] else SweepStatus.done
    if p["running"] or p["done"] or p["failed"]:
        return SweepStatus.running
    return SweepStatus.pending


_SWEEPS = cast(Table, Sweep.__table__)
_MEMBERS = cast(Table, SweepTrial.__table__)
# statements built once, executed on the tables: the dispatcher refreshes its sweeps' status after
# every batch of results, and building them (and the ORM's load of the sweep) was most of that
_ANY = select(exists().where(_MEMBERS.c.sweep_id == bindparam("a_sweep"), _MEMBERS.c.trial_id == _TRIALS.c.id,
                             _TRIALS.c.status.in_(bindparam("a_statuses", expanding=True))))
_SWEEP_STATUS = select(_SWEEPS.c.status).where(_SWEEPS.c.id == bindparam("s_sweep"))
_SWEEPS_OF_TRIALS = (select(_SWEEPS.c.id, _SWEEPS.c.status).where(_SWEEPS.c.id.in_(
    select(_MEMBERS.c.sweep_id).where(_MEMBERS.c.trial_id.in_(bindparam("s_trials", expanding=True))))))


def _any(session: Session, sweep_id: int, *statuses: TrialStatus) -> bool:
    return bool(session.connection().execute(_ANY, {"a_sweep": sweep_id, "a_statuses": list(statuses)}).scalar())


def current_status(session: Session, sweep_id: int, stored: str) -> SweepStatus:
    """``derive_status``'s answer from at most three EXISTS probes, not a count of every trial
    (0.4 s on SQLite and 1.4 s on PostgreSQL for a million, after every batch of results)."""
    if stored == SweepStatus.cancelled:
        return SweepStatus.cancelled
    if not _any(session, sweep_id, TrialStatus.pending, TrialStatus.running):
        return SweepStatus.failed if _any(session, sweep_id, TrialStatus.failed) else SweepStatus.done
    if _any(session, sweep_id, TrialStatus.running, TrialStatus.done, TrialStatus.failed):
        return SweepStatus.running
    return SweepStatus.pending


def refresh_sweep_status(*, session: Session, sweep_id: int, counts: dict[str, int] | None = None) -> SweepStatus:
    """Store a sweep's status as its trials now make it (the writers call this: enqueue and
    the dispatcher); ``counts``: its ``progress``, when the caller has it already."""
    stored = session.connection().execute(_SWEEP_STATUS, {"s_sweep": sweep_id}).scalar()
    if stored is None:
        raise NotFound(f"sweep {sweep_id} not found")
    return _store_status(session, sweep_id, stored, counts)


def refresh_statuses_of_trials(*, session: Session, trial_ids: Sequence[int]) -> dict[int, SweepStatus]:
    """``refresh_sweep_status`` of every sweep that holds one of these trials (the dispatcher's,
    after a batch of results): each sweep's status by id."""
    if not trial_ids:
        return {}
    sweeps = session.connection().execute(_SWEEPS_OF_TRIALS, {"s_trials": list(trial_ids)}).tuples().all()
    return {sweep_id: _store_status(session, sweep_id, stored, None) for sweep_id, stored in sweeps}


def _store_status(session: Session, sweep_id: int, stored: str, counts: dict[str, int] | None) -> SweepStatus:
    status = derive_status(stored, counts) if counts else current_status(session, sweep_id, stored)
    if status != stored:
        # a few times in a sweep's life: through the ORM, so that a sweep the session holds (the one
        # enqueue_sweep returns) says it too, and flushed, so that the statements above read it
        sweep = session.get_one(Sweep, sweep_id)
        sweep.status = status
        if status in (SweepStatus.done, SweepStatus.failed):
            sweep.finished_at = utcnow()
        session.flush()
    return status
