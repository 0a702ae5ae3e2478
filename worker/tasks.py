"""The Ray task that runs one trial (the one place trials meet Ray)."""

from typing import Any

import ray

import core

# system failures (a dead worker process) are retried; an exception in the trial is data
TASK_RETRIES = 3


@ray.remote(max_retries=TASK_RETRIES, retry_exceptions=False)
def run_trial_task(env: str, algorithm: str, params: dict[str, Any], steps: int, seed: int,
                   curve_points: int) -> dict[str, Any]:
    result = core.run_trial(env, algorithm, params, steps, seed, curve_points)
    return {"result": result, "node_id": ray.get_runtime_context().get_node_id()}
