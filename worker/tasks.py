"""The Ray task that runs one trial (the one place trials meet Ray)."""

import os
from typing import Any

import ray

import core

# system failures (a dead worker process) are retried; an exception in the trial is data
TASK_RETRIES = 3
# trials are batch work: where they share a machine with the service, its requests come
# first (a CPU left idle by the service is still the trials'); nice 10 of 19
TRIAL_NICENESS = 10


@ray.remote(max_retries=TASK_RETRIES, retry_exceptions=False)
def run_trial_task(env: str, algorithm: str, params: dict[str, Any], steps: int, seed: int,
                   curve_points: int) -> dict[str, Any]:
    current = os.getpriority(os.PRIO_PROCESS, 0)
    if current < TRIAL_NICENESS:  # absolute, so a reused worker process is not lowered again
        os.setpriority(os.PRIO_PROCESS, 0, TRIAL_NICENESS)
    result = core.run_trial(env, algorithm, params, steps, seed, curve_points)
    return {"result": result, "node_id": ray.get_runtime_context().get_node_id()}
