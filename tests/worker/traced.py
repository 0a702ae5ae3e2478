"""The dispatcher's task with a trace: every attempt at a batch first writes a file, named by
its worker process's pid, listing its trials as ``trial_id:seed``, so that a test can find the
process that runs a trial, kill it, and count the attempts."""

import os
from pathlib import Path

import ray

from worker.tasks import TASK_RETRIES, run_trials_task


@ray.remote(max_retries=TASK_RETRIES, retry_exceptions=False)
def _run_traced(folder, trials):
    (Path(folder) / f"attempt-{trials[0].trial_id}.{os.getpid()}").write_text(
        " ".join(f"{c.trial_id}:{c.seed}" for c in trials))
    return run_trials_task._function(trials)


def traced_task(folder: Path):  # noqa: ANN201 - stands in for worker.dispatcher.run_trials_task
    class Traced:
        @staticmethod
        def remote(trials):
            return _run_traced.remote(str(folder), trials)

    return Traced


def attempts(folder: Path) -> list[tuple[int, list[tuple[int, int]]]]:
    """Every attempt so far: its worker process's pid and its trials (id, seed)."""
    out = []
    for path in folder.glob("attempt-*"):
        trials = [tuple(map(int, t.split(":"))) for t in path.read_text().split()]
        out.append((int(path.suffix[1:]), trials))
    return out
