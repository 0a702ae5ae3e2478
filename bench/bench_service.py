"""End-to-end throughput of the embedded service: 1,000 tiny trials (beside Ray Tune's grid
search running the same trials), and the cp-trace sweep (beside its trials sent to Ray by the
dispatcher's own batching with no service and no database around it).

    .venv/bin/python bench/bench_service.py [--repeat N] [--skip-cp-trace] [--skip-tune] [--tune-defaults]

Run by hand, not in CI.  Starts the app in-process with its dispatcher on an embedded Ray
and a fresh SQLite database, as `mlsweep serve` does.  The peer needs the ``bench`` extra
(``pip install -c constraints.txt -e ".[bench]"``): Ray Tune runs the same 1,000
``core.run_trial`` calls as a grid search on the same Ray, once with ``reuse_actors=True``
and (``--tune-defaults``: 0.5 trials/s, half an hour) with its defaults; its figures print
beside ours, with their ratio. Each of our measurements is repeated ``--repeat`` times on new
trials (the grid moved by a hair each time: a stored trial is never run again) and the
median printed.  Each cp-trace sweep is followed by the same trials on bare Ray, as the dispatcher
packs and collects them but with nothing claimed, leased or stored: the ratio no service around
these trials could beat, printed beside the service's; and bare Ray's against the trials' whole
time in their tasks (their set-up too), which says how much of that is the trials' own.
"""

import argparse
import os
import statistics
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from fastapi.testclient import TestClient  # noqa: E402

from core.costs import CostModel  # noqa: E402
from service.cli.main import embedded_service  # noqa: E402
from service.store.claims import ClaimedTrial  # noqa: E402
from service.store.specs import SweepSpec, expand  # noqa: E402
from worker.dispatcher import Dispatcher, start_ray  # noqa: E402

TINY = {"name": "tiny", "env": "cartpole", "algorithm": "ac", "steps": 100, "seeds": 100,
        "grid": {"alpha_r": [0.01 * (i + 1) for i in range(10)]}, "curve_points": 10}
CP_TRACE = {"name": "cp-trace", "env": "cartpole", "algorithm": "double_ac", "steps": 10_000, "seeds": 30,
            "params": {"alpha_theta": 0.001, "alpha_w": 0.001, "alpha_theta_hat": 0.01, "alpha_w_hat": 0.001,
                       "alpha_r": 0.05},
            "grid": {"lambda_w": [0.9375, 0.75, 0.0], "lambda_theta": [0.9375, 0.75, 0.0]}}


def run(client: TestClient, spec: dict) -> tuple[float, list[dict]]:
    """Seconds from the submit to the sweep's end as the service recorded it (``finished_at``):
    polled once a second, as ``mlsweep reproduce`` does (the end's time is the service's, so the
    polling adds no wait)."""
    start = time.time()
    sid = client.post("/sweeps", json=spec).json()["id"]
    while (sweep := client.get(f"/sweeps/{sid}").json())["status"] not in ("done", "failed"):
        time.sleep(1.0)
    wall = datetime.fromisoformat(sweep["finished_at"]).timestamp() - start
    return wall, client.get(f"/sweeps/{sid}/trials").json()["trials"]


def bare_ray(spec: dict, trials: list[dict]) -> tuple[float, float, float]:
    """Wall seconds of the sweep's trials on bare Ray as the dispatcher batches and collects them
    (in the service's order, at the cost per step ``trials`` measured), with no database -- the
    path around the trials that is Ray's and the batching's alone -- their seconds' sum, and the
    sum of their whole times in their tasks (their set-up too: the tables, the streams)."""
    configs, seeds = expand(SweepSpec.model_validate(spec), max_trials=10**9)
    claimed = [ClaimedTrial(i * len(seeds) + j, i, seed, c.env, c.algorithm, c.params, c.steps, c.curve_points)
               for i, c in enumerate(configs) for j, seed in enumerate(seeds)]
    steps = sum(c.steps for c in claimed)
    costs = CostModel(per_step={(spec["env"], spec["algorithm"]): sum(t["seconds"] for t in trials) / steps})
    dispatcher = Dispatcher(sessions=None, costs=costs)  # type: ignore[arg-type] - nothing is claimed or stored
    capacity = dispatcher.capacity()
    dispatcher._claimed.extend(claimed)
    start, busy, whole, done = time.perf_counter(), 0.0, 0.0, 0
    while done < len(claimed):
        dispatcher._submit(capacity)
        for _, out, error in dispatcher._wait(timeout=1.0):
            assert out is not None, error
            busy += out["result"].seconds
            whole += out["wall_seconds"]
            done += 1
    return time.perf_counter() - start, busy, whole


def tune_trial(config: dict) -> dict:
    """One of TINY's trials, as a Ray Tune function trainable."""
    import core

    r = core.run_trial("cartpole", "ac", {"alpha_r": config["alpha_r"]}, 100, config["seed"], 10)
    return {"total_return": r.total_return}


def run_tune(storage: str, reuse_actors: bool) -> float:
    """Wall seconds of Ray Tune's grid search over TINY's 1,000 trials."""
    from ray import tune

    space = {"alpha_r": tune.grid_search(TINY["grid"]["alpha_r"]), "seed": tune.grid_search(list(range(TINY["seeds"])))}
    start = time.perf_counter()
    tuner = tune.Tuner(tune.with_resources(tune_trial, {"cpu": 1}), param_space=space,
                       tune_config=tune.TuneConfig(reuse_actors=reuse_actors),
                       run_config=tune.RunConfig(storage_path=storage, verbose=0))
    results = tuner.fit()
    wall = time.perf_counter() - start
    assert len(results) == 1000 and not results.errors, results.errors
    return wall


def moved(spec: dict, k: int) -> dict:
    """The spec with its first swept values moved by k hairs: the same work, new trials."""
    grid = dict(spec["grid"])
    name, values = next(iter(grid.items()))
    grid[name] = [v + k * 1e-9 for v in values]
    return {**spec, "name": f"{spec['name']} #{k}", "grid": grid}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=5, help="runs of each of our measurements (median printed)")
    parser.add_argument("--skip-cp-trace", action="store_true")
    parser.add_argument("--skip-tune", action="store_true", help="do not run the Ray Tune peer")
    parser.add_argument("--tune-defaults", action="store_true", help="also run Tune with its defaults (slow)")
    args = parser.parse_args()
    os.environ.setdefault("RAY_AIR_NEW_OUTPUT", "0")
    start_ray(None)
    import ray

    cpus = ray.cluster_resources()["CPU"]
    print(f"machine: {os.cpu_count()} CPUs; Ray sees {cpus:.0f}")
    with tempfile.TemporaryDirectory() as tmp:
        with embedded_service(f"sqlite:///{tmp}/bench.db") as client:
            run(client, {**TINY, "seeds": 4, "name": "warm-up"})  # compile in every Ray worker
            walls = []
            for k in range(args.repeat):
                wall, trials = run(client, moved(TINY, k))
                assert len(trials) == 1000
                walls.append(wall)
            ours = 1000 / statistics.median(walls)
            print(f"mlsweep, 1,000 trials of 100 steps: median {statistics.median(walls):6.2f} s wall of "
                  f"{args.repeat} ({', '.join(f'{w:.2f}' for w in walls)}), {ours:6.0f} trials/s (goal >= 1,000)")
            if not args.skip_cp_trace:
                ratios, bare, bare_whole = [], [], []
                for k in range(args.repeat):
                    service_cpu = time.process_time()  # this process: the API, the dispatcher, Ray's driver
                    wall, trials = run(client, moved(CP_TRACE, k))
                    service_cpu = time.process_time() - service_cpu
                    busy = sum(t["seconds"] for t in trials)
                    trial_cpu = sum(t["cpu_seconds"] or t["seconds"] for t in trials)
                    ratios.append(wall / (busy / cpus))
                    bare_wall, bare_busy, bare_in_tasks = bare_ray(moved(CP_TRACE, k), trials)
                    bare.append(bare_wall / (bare_busy / cpus))
                    bare_whole.append(bare_wall / (bare_in_tasks / cpus))
                    print(f"cp-trace, 270 trials: {wall:.1f} s wall; sum of trial seconds / CPUs = "
                          f"{busy / cpus:.1f} s; ratio {ratios[-1]:.3f}, on bare Ray {bare[-1]:.3f}"
                          f" ({bare_whole[-1]:.3f} of the trials' whole time)  (trials' CPU {trial_cpu / busy:.0%}"
                          f" of their seconds; the service's process {service_cpu:.2f} CPU-s)")
                print(f"cp-trace ratio, median of {args.repeat}: {statistics.median(ratios):.3f} (goal <= 1.05); "
                      f"the same trials on bare Ray, batched as the dispatcher does: {statistics.median(bare):.3f}, "
                      f"{statistics.median(bare_whole):.3f} of their whole time in their tasks (their set-up too)")
        if not args.skip_tune:
            for reuse in (True, False) if args.tune_defaults else (True,):
                wall = run_tune(f"{tmp}/tune-{reuse}", reuse)
                print(f"Ray Tune grid search, the same 1,000 trials, reuse_actors={reuse}: {wall:6.2f} s wall,"
                      f" {1000 / wall:6.1f} trials/s; mlsweep / Tune = {ours / (1000 / wall):.1f}")


if __name__ == "__main__":
    main()
