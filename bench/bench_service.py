"""End-to-end throughput of the embedded service: 1,000 tiny trials, and the cp-trace sweep.

    .venv/bin/python bench/bench_service.py [--skip-cp-trace]

Run by hand, not in CI.  Starts the app in-process with its dispatcher on an embedded Ray
and a fresh SQLite database, as `mlsweep serve` does.
"""

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fastapi.testclient import TestClient  # noqa: E402

from service.cli.main import embedded_service  # noqa: E402
from worker.dispatcher import start_ray  # noqa: E402

TINY = {"name": "tiny", "env": "cartpole", "algorithm": "ac", "steps": 100, "seeds": 100,
        "grid": {"alpha_r": [0.01 * (i + 1) for i in range(10)]}, "curve_points": 10}
CP_TRACE = {"name": "cp-trace", "env": "cartpole", "algorithm": "double_ac", "steps": 10_000, "seeds": 30,
            "params": {"alpha_theta": 0.001, "alpha_w": 0.001, "alpha_theta_hat": 0.01, "alpha_w_hat": 0.001,
                       "alpha_r": 0.05},
            "grid": {"lambda_w": [0.9375, 0.75, 0.0], "lambda_theta": [0.9375, 0.75, 0.0]}}


def run(client: TestClient, spec: dict) -> tuple[float, list[dict]]:
    start = time.perf_counter()
    sid = client.post("/sweeps", json=spec).json()["id"]
    while client.get(f"/sweeps/{sid}").json()["status"] not in ("done", "failed"):
        time.sleep(0.05)
    wall = time.perf_counter() - start
    return wall, client.get(f"/sweeps/{sid}/trials").json()["trials"]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--skip-cp-trace", action="store_true")
    args = parser.parse_args()
    start_ray(None)
    import ray

    cpus = ray.cluster_resources()["CPU"]
    with tempfile.TemporaryDirectory() as tmp:
        with embedded_service(f"sqlite:///{tmp}/bench.db") as client:
            run(client, {**TINY, "seeds": 4, "name": "warm-up"})  # compile in every Ray worker
            wall, trials = run(client, TINY)
            print(f"machine: {os.cpu_count()} CPUs; Ray sees {cpus:.0f}")
            print(f"1,000 trials of 100 steps: {wall:.2f} s wall, {len(trials) / wall:.0f} trials/s (goal >= 200)")
            if not args.skip_cp_trace:
                wall, trials = run(client, CP_TRACE)
                busy = sum(t["seconds"] for t in trials)
                print(f"cp-trace, 270 trials: {wall:.1f} s wall; sum of trial seconds / CPUs = {busy / cpus:.1f} s;"
                      f" ratio {wall / (busy / cpus):.3f} (goal <= 1.15)")


if __name__ == "__main__":
    main()
