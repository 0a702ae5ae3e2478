"""The work a sweep has left, estimated before it runs: its trials not yet done, at the cost per
step that the database's newest finished trials of each environment and algorithm measured
(``core.costs`` priors where none has finished). The dispatcher starts its model from the same
measurements, so the estimate a submit prints and the one batching uses are one."""

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from core.costs import CostModel, work
from service.store.models import Config, SweepTrial, Trial, TrialStatus

RECENT = 10_000  # finished trials read for the measured rates (the newest: this machine, this code)


@dataclass(frozen=True)
class Estimate:
    trials: int  # to run (not done yet)
    seconds: float  # their work on one CPU


def observed(session: Session, recent: int = RECENT) -> dict[tuple[str, str], tuple[float, int]]:
    """Seconds and steps of the newest finished trials, per environment and algorithm: their CPU
    time where it was kept (a busy machine stretches wall time, not CPU time), else wall time."""
    spent = func.coalesce(Trial.cpu_seconds, Trial.seconds).label("seconds")
    newest = (select(Trial.config_id, spent).where(Trial.status == TrialStatus.done, Trial.seconds.is_not(None))
              .order_by(Trial.id.desc()).limit(recent).subquery())
    rows = session.execute(select(Config.env, Config.algorithm, func.sum(newest.c.seconds), func.sum(Config.steps))
                           .join(newest, newest.c.config_id == Config.id)
                           .group_by(Config.env, Config.algorithm)).all()
    return {(env, algorithm): (float(seconds), int(steps)) for env, algorithm, seconds, steps in rows}


def model(session: Session) -> CostModel:
    return CostModel.from_observed(observed(session))


def estimate(session: Session, sweep_ids: Sequence[int], probe: Callable[[], float] | None = None) -> Estimate:
    """The work of the sweeps' trials that are not done, each trial once however many of the sweeps
    hold it (a trial another sweep finished costs nothing).  Kinds of trial that no finished trial
    measured cost their priors, scaled by ``probe()`` where it is given (``core.costs.machine_scale``:
    the trials run on this machine), else as the measured kinds ran against theirs."""
    left = (select(Trial.id, Trial.config_id).join(SweepTrial, SweepTrial.trial_id == Trial.id)
            .where(SweepTrial.sweep_id.in_(sweep_ids), Trial.status != TrialStatus.done).distinct().subquery())
    groups = session.execute(select(Config.env, Config.algorithm, Config.steps, func.count())
                             .join(left, left.c.config_id == Config.id)
                             .group_by(Config.env, Config.algorithm, Config.steps)).tuples().all()
    measured = observed(session)
    unmeasured = any((env, algorithm) not in measured for env, algorithm, *_ in groups)
    scale = probe() if probe is not None and unmeasured else None
    return Estimate(sum(n for *_, n in groups), work(CostModel.from_observed(measured, scale), groups))


def submitted(session: Session, sweep_id: int, n_configs: int, n_trials: int,
              probe: Callable[[], float] | None = None) -> dict[str, Any]:
    """What a submit answers: the sweep's size, and the trials and work it has left."""
    left = estimate(session, [sweep_id], probe)
    return {"id": sweep_id, "n_configs": n_configs, "n_trials": n_trials, "to_run": left.trials,
            "estimated_seconds": left.seconds}
