"""Speed of core.run_trial beside the plain reference, compile and start-up times, and
the estimated time of the thesis' sweeps (design §7) on this machine.

Two estimates of the thesis' sweeps, side by side: the one ``mlsweep submit`` prints on an
empty database (``core.costs`` priors: a cost per step for each environment and algorithm),
and a measurement of full-length trials of some of each sweep's own configurations (a
trial's cost grows with the tiles that change per step, i.e. with what the agent learns, so
the default parameters would underestimate it). The priors are set from that measurement:
``--calibrate`` prints them, per environment and algorithm, over every sampled configuration.

    .venv/bin/python bench/bench_core.py [--quick] [--estimate-only] [--calibrate] [--specs specs/next]
    .venv/bin/python bench/bench_core.py --calibrate-from REPORT/mlsweep.db [--probe S]   # after mlsweep reproduce

Run by hand, not in CI: the figures are medians of a few runs on a shared machine.
"""

import argparse
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import core  # noqa: E402
from core.costs import (  # noqa: E402
    PROBE,
    CostModel,
    host_cpu,
    machine_priors,
    machine_scale,
    probe_seconds,
    trial_cpu_seconds,
)
from service.store.specs import SweepSpec, expand  # noqa: E402
from tests.reference.agents import reference_trial  # noqa: E402

# The thesis' own C++ code, built and timed on a machine of this kind: microseconds per step.
THESIS_US = {("cartpole", "ac"): 23.0, ("cartpole", "catv"): 62.0, ("cartpole", "double_ac"): 1250.0,
             ("mountaincar", "ac"): 5.9, ("mountaincar", "catv"): 16.9}
GOALS = {("mountaincar", "catv"): 400_000, ("mountaincar", "ac"): 600_000, ("cartpole", "catv"): 150_000,
         ("cartpole", "double_ac"): 100_000, ("cartpole", "ac"): 250_000, ("pendulum", "catv"): 500_000,
         ("acrobot", "catv"): 250_000}
SPECS = ROOT / "specs" / "thesis"


def thesis_params(env: str) -> dict:
    """The thesis' trace decays: lambda_w 0.9375; lambda_theta 0.75 (cart pole) or 0 (mountain car, and the
    new problems, whose sweeps take mountain car's values)."""
    return {"lambda_w": 0.9375, "lambda_theta": 0.75 if env == "cartpole" else 0.0}


def fast_rate(env: str, algorithm: str, steps: int, repeats: int) -> float:
    seconds = [core.run_trial(env, algorithm, thesis_params(env), steps, seed, 10).seconds
               for seed in range(repeats)]
    return steps / statistics.median(seconds)


def reference_rate(env: str, algorithm: str, steps: int, repeats: int) -> float:
    seconds = []
    for seed in range(repeats):
        start = time.perf_counter()
        reference_trial(env, algorithm, thesis_params(env), steps, seed, 10)
        seconds.append(time.perf_counter() - start)
    return steps / statistics.median(seconds)


def fresh_process_seconds(cache_dir: str) -> float:
    """Wall time of a new process that imports core and runs a 1,000-step trial."""
    code = "import core; core.run_trial('cartpole', 'double_ac', {}, 1000, 0)"
    env = {**os.environ, "NUMBA_CACHE_DIR": cache_dir, "PYTHONPATH": str(ROOT)}
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, env=env)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer and shorter runs")
    parser.add_argument("--estimate-only", action="store_true", help="only the estimate of the thesis' sweeps")
    parser.add_argument("--calibrate", action="store_true", help="print the priors the sampled trials measure")
    parser.add_argument("--specs", type=Path, default=SPECS, help=f"the sweeps to estimate (default {SPECS})")
    parser.add_argument("--calibrate-from", metavar="DB", help="print the priors a finished reproduction's database"
                        " (its trials' CPU time) measured, and stop")
    parser.add_argument("--probe", type=float, metavar="S", help="with --calibrate-from: the probe's seconds on"
                        " the machine that ran it (else the median of 10 timed now, each in a new process)")
    args = parser.parse_args()
    if args.calibrate_from:
        return calibrate_from(args.calibrate_from, args.probe)
    if not args.estimate_only:
        speeds(args)
    estimate(args.specs, 4 if args.quick else None, args.calibrate)


def speeds(args: argparse.Namespace) -> None:
    repeats = 3 if args.quick else 5
    fast_steps = {"cartpole": 20_000 if args.quick else 50_000,
                  "mountaincar": 100_000 if args.quick else 500_000,
                  "pendulum": 100_000 if args.quick else 500_000,
                  "acrobot": 50_000 if args.quick else 200_000}
    ref_steps = 200 if args.quick else 500

    with tempfile.TemporaryDirectory() as cache:
        cold = fresh_process_seconds(cache)
        warm = statistics.median(fresh_process_seconds(cache) for _ in range(3))
    core.run_trial("cartpole", "ac", {}, 10, 0, 1)  # load this process's cache

    print(f"machine: {os.cpu_count()} CPUs, {os.uname().machine}, Python {sys.version.split()[0]}")
    print(f"fresh process, empty cache (compile) + 1,000-step trial: {cold:6.2f} s")
    print(f"fresh process, warm cache + 1,000-step trial:           {warm:6.2f} s   (goal <= 3 s)")
    print()
    header = f"{'env':12s} {'algorithm':10s} {'run_trial':>12s} {'reference':>11s} {'ratio':>8s}" \
             f" {'us/step':>8s} {'thesis C++':>11s} {'goal':>9s}"
    print(header + "\n" + "-" * len(header))
    for env in fast_steps:
        for algorithm in ("ac", "catv", "double_ac"):
            fast = fast_rate(env, algorithm, fast_steps[env], repeats)
            ref = reference_rate(env, algorithm, ref_steps, 3)
            thesis = THESIS_US.get((env, algorithm))
            goal = GOALS.get((env, algorithm))
            print(f"{env:12s} {algorithm:10s} {fast:12,.0f} {ref:11,.0f} {fast / ref:8.0f}"
                  f" {1e6 / fast:8.2f} {f'{thesis:.1f} us' if thesis else '-':>11s}"
                  f" {f'{goal:,}' if goal else '-':>9s}")
    print("(steps per second, medians; the reference over short runs)")
    print()


def calibrate_from(db: str, start_probe: float | None = None, probes: int = 10) -> None:
    """The cost per step of every trial a database holds, per environment and algorithm: the
    priors as a full reproduction measured them (all its configurations and seeds, run as they run:
    a kind of CPU's priors stand at that speed, core.costs); and the probe's time with them, which
    only a CPU of no known kind is scaled by (the default priors): ``start_probe``, or else the
    median of ``probes`` timed now, each in a new process (on the machine that ran the
    reproduction, with nothing else running)."""
    from service.store.costs import observed
    from service.store.engine import Store

    store = Store.open(db if "://" in db else f"sqlite:///{db}", pool_size=1)
    try:
        with store.read() as session:
            measured = observed(session, recent=10**9)
    finally:
        store.close()
    probe, source = start_probe, "the probe timed before them"
    if probe is None:
        code = "from core.costs import probe_seconds; print(probe_seconds())"
        times = [float(subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, capture_output=True,
                                      text=True).stdout) for _ in range(probes)]
        probe, source = statistics.median(times), \
            f"the probe's time in {probes} new processes ({min(times):.4f}-{max(times):.4f} s)"
    print(f"per-step costs of the trials of {db}, and {source}: core.costs.PRIORS[{host_cpu()!r}]")
    print(priors_literal(measured, probe))


def priors_literal(measured: Mapping[tuple[str, str], Sequence[float]], probe: float) -> str:
    """``core.costs.Priors(...)`` of measured (seconds, steps) by kind and a probe time, to paste."""
    return ("Priors({" + ", ".join(f"({env!r}, {algorithm!r}): {seconds / steps:.3g}"
                                   for (env, algorithm), (seconds, steps) in sorted(measured.items()))
            + f"}}, probe_seconds={probe:.4f})")


def warm(kinds: list[tuple[str, str]]) -> None:
    """A pool process's compiled code loaded before anything is timed."""
    for env, algorithm in kinds:
        core.run_trial(env, algorithm, {}, 10, 0, 1)


def estimate(specs: Path, per_sweep: int | None, calibrate: bool) -> None:
    """The sweeps of ``specs`` (the thesis'): the priors' estimate (what a submit prints on an empty
    database, and scaled by ``core.costs.machine_scale``, what mlsweep reproduce prints) beside full-length
    trials of each sweep's configurations (seed 0; ``per_sweep`` of them, a fixed choice: a sample
    of a grid misses by 10 % and more what its trials cost, which depends on their parameters).  The
    trials run as a reproduction runs them, one a CPU at a time (two at once run slower than one
    alone), and cost their CPU time, as the cost model learns it; the probe runs alone before
    each sweep's sample, as mlsweep reproduce runs it before its trials on a CPU of no known kind."""
    cpus = os.cpu_count() or 1
    sweeps = [(path.stem, SweepSpec.model_validate_json(path.read_text())) for path in sorted(specs.glob("*.json"))]
    kinds = sorted({(spec.env, spec.algorithm) for _, spec in sweeps})
    rows, probes = [], []
    measured: dict[tuple[str, str], list[float]] = {}  # seconds, steps
    seen: set[str] = set()
    with ProcessPoolExecutor(cpus, initializer=warm, initargs=(kinds,)) as pool:
        list(pool.map(time.sleep, [0.5] * cpus))  # every process started and warm
        for name, spec in sweeps:
            probes.append(probe_seconds())
            configs, seeds = expand(spec, max_trials=10**9)
            chosen = random.Random(name).sample(configs, min(per_sweep or len(configs), len(configs)))
            seconds = statistics.mean(pool.map(trial_cpu_seconds, *zip(*[(c.env, c.algorithm, c.params, c.steps, 0,
                                                                           c.curve_points) for c in chosen],
                                                                         strict=True)))
            tally = measured.setdefault((spec.env, spec.algorithm), [0.0, 0])
            tally[0] += seconds * len(chosen)
            tally[1] += spec.steps * len(chosen)
            trials = sum(c.hash not in seen for c in configs) * len(seeds)  # a shared configuration runs once
            seen.update(c.hash for c in configs)
            rows.append((name, spec, trials, seconds))
    probes.append(probe_seconds())
    priors, scaled = CostModel(), CostModel(prior_scale=machine_scale())
    print(f"estimated work of the sweeps of {specs}: the priors (as mlsweep submit), scaled for this machine"
          f" ({scaled.prior_scale:.2f}: as mlsweep reproduce), and {per_sweep or 'all'} of each sweep's"
          f" configurations run at full length, {cpus} at a time (CPU seconds)")
    print(f"{'sweep':26s} {'algorithm':10s} {'trials':>7s} {'steps':>15s} {'prior h':>8s} {'scaled h':>9s}"
          f" {'s/trial':>8s} {'core-hours':>11s}")
    total = total_prior = total_scaled = 0.0
    for name, spec, trials, seconds in rows:
        prior = trials * priors.estimate(spec.env, spec.algorithm, spec.steps)
        prior_here = trials * scaled.estimate(spec.env, spec.algorithm, spec.steps)
        total += seconds * trials
        total_prior += prior
        total_scaled += prior_here
        print(f"{name:26s} {spec.algorithm:10s} {trials:7d} {trials * spec.steps:15,d} {prior / 3600:8.2f}"
              f" {prior_here / 3600:9.2f} {seconds:8.2f} {seconds * trials / 3600:11.2f}")
    print(f"all sweeps: priors {total_prior / 3600:.2f} core-hours, scaled {total_scaled / 3600:.2f}"
          f" ({total_scaled / 3600 / cpus:.2f} h on {cpus} CPUs); sampled {total / 3600:.2f} core-hours"
          f" ({total / 3600 / cpus:.2f} h on {cpus} CPUs; goal: 40 min)")
    print(f"the probe ({PROBE[0]} {PROBE[1]}, {PROBE[3]:,} steps), before each sweep and after the last: "
          + ", ".join(f"{p:.4f}" for p in probes) + f" s (the {host_cpu()} priors': {machine_priors().probe_seconds})")
    if calibrate:
        print(f"per-step costs of the sampled trials, the probes' median (core.costs.PRIORS[{host_cpu()!r}]):")
        print(priors_literal(measured, statistics.median(probes)))


if __name__ == "__main__":
    main()
