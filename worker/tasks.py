"""The Ray task that runs a batch of trials (the one place trials meet Ray), and a new worker's warm-up.

Small trials cost more to send, schedule and record than to run, so the dispatcher packs
them into one task of about a fixed amount of work (``core.costs``); a long trial goes
alone.  An exception in a trial is that trial's outcome, not the batch's: the others run on.
A worker process that dies takes the whole batch with it, and Ray runs the batch again;
results are recorded once whatever runs twice (``service.store.queue.record_result``).
"""

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
import ray

from core.envs import environment, step
from core.trial import Prepared, TrialResult, prepare, run_prepared, timed
from core.workspace import Workspace
from service.store.claims import ClaimedTrial

# system failures (a dead worker process) are retried; an exception in the trial is data
TASK_RETRIES = 3
# trials are batch work: where they share a machine with the service, its requests come
# first (a CPU left idle by the service is still the trials'). Ray starts its workers at
# nice 15 (its worker_niceness), which is left so; a cluster set below 10 is brought to 10
TRIAL_NICENESS = 10


@dataclass(frozen=True)
class Outcome:
    trial_id: int
    result: TrialResult | None  # None: the trial raised
    error: str | None
    wall_seconds: float  # the trial's whole time in the task, numba's compiling left out (core.trial.timed)


def run_claimed(p: Prepared, c: ClaimedTrial, workspace: Workspace) -> TrialResult:
    """A claimed trial of the prepared configuration ``p`` (its own)."""
    return run_prepared(p, c.steps, c.seed, c.curve_points, workspace=workspace)[0]


def run_batch(trials: Sequence[ClaimedTrial],
              run: Callable[[Prepared, ClaimedTrial, Workspace], TrialResult] = run_claimed) -> list[Outcome]:
    """Each trial in turn, its result or its error.  A configuration is prepared once for all
    its seeds in the batch, and the trials share one workspace (``core.workspace``: a trial's
    weights reused by the next of the same shape)."""
    out = []
    workspace = Workspace()
    prepared: dict[int, Prepared] = {}
    for c in trials:
        (result, error), wall, _ = timed(partial(_run_one, c, prepared, workspace, run))
        out.append(Outcome(c.trial_id, result, error, wall))
    return out


def _run_one(c: ClaimedTrial, prepared: dict[int, Prepared], workspace: Workspace,
             run: Callable[[Prepared, ClaimedTrial, Workspace], TrialResult]) -> tuple[TrialResult | None, str | None]:
    """A trial's result, or its error; its configuration prepared here if the batch has not yet."""
    try:
        if c.config_id not in prepared:
            prepared[c.config_id] = prepare(c.env, c.algorithm, c.params)
        return run(prepared[c.config_id], c, workspace), None
    except Exception as e:  # noqa: BLE001 - the trial's own failure is its outcome
        return None, f"{type(e).__name__}: {e}"


def lower_priority() -> None:
    current = os.getpriority(os.PRIO_PROCESS, 0)
    if current < TRIAL_NICENESS:  # absolute, so a reused worker process is not lowered again
        os.setpriority(os.PRIO_PROCESS, 0, TRIAL_NICENESS)


@ray.remote(max_retries=TASK_RETRIES, retry_exceptions=False)
def run_trials_task(trials: list[ClaimedTrial]) -> dict[str, Any]:
    lower_priority()
    return {"outcomes": run_batch(trials), "node_id": ray.get_runtime_context().get_node_id()}


@ray.remote(max_retries=0)
def warm_up_task() -> None:
    """What a new worker process would otherwise do before its first trial computes, about a
    second: import this module (Ray does, to run this), and numba's first compiled call, which
    loads numba's own implementations of NumPy (0.3-0.5 s) before the kernel it calls."""
    lower_priority()
    cartpole = environment("cartpole")
    step(cartpole.name, np.zeros(len(cartpole.variables)), 0.0)
