"""Speed of this checkout's core.run_trial side by side with another copy of core, cell by cell.

    git archive HEAD~1 core | tar -x -C /tmp/base     # the copy to compare with
    .venv/bin/python bench/compare_core.py /tmp/base [--rounds 7] [--cells pendulum:catv,acrobot:catv]
    .venv/bin/python bench/compare_core.py /tmp/base --spec specs/thesis/mc-trace.json [--configs 3]

Two long-lived processes, one per copy (each with its own numba cache), take turns trial by
trial, alternating which goes first, so that both see the same machine at the same time;
the medians of their steps per second and the ratio are printed for each environment and
algorithm, at the thesis' trace decays (as in bench_core.py).  Cells that the other copy
does not know are timed for this one only.  With ``--spec`` the cells are instead some of
that sweep's own configurations at its full length (what a reproduction runs: a trial's cost
grows with what its agent learns, so the default parameters can hide a change).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_core import thesis_params  # noqa: E402
from service.store.specs import SweepSpec, expand  # noqa: E402

STEPS = {"cartpole": 30_000, "mountaincar": 300_000, "pendulum": 300_000, "acrobot": 100_000}
SERVE = """
import json, sys
import core
for line in sys.stdin:
    env, algorithm, params, steps, seed = json.loads(line)
    try:
        seconds = core.run_trial(env, algorithm, params, steps, seed, 10).seconds
    except Exception as e:
        seconds = None
    print(json.dumps(seconds), flush=True)
"""


class Cell(NamedTuple):
    """One timed trial's settings, run at each round's seed."""

    label: str
    env: str
    algorithm: str
    params: dict
    steps: int


def default_cells(wanted: str | None) -> list[Cell]:
    """Every environment and algorithm (or the ``ENV:ALGORITHM,...`` wanted) at the thesis' decays."""
    known = [(env, algorithm) for env in STEPS for algorithm in ("ac", "catv", "double_ac")]
    pairs = known
    if wanted:
        pairs = [tuple(cell.split(":", 1)) for cell in wanted.split(",")]  # type: ignore[misc]
        if unknown := [c for c in pairs if c not in known]:
            raise SystemExit(f"unknown cells {unknown}; known: {known}")
    return [Cell(f"{env} {algorithm}", env, algorithm, thesis_params(env), STEPS[env]) for env, algorithm in pairs]


def spec_cells(paths: list[Path], per_spec: int) -> list[Cell]:
    """``per_spec`` of each sweep's configurations, spread evenly over its grid, at full length."""
    cells = []
    for path in paths:
        configs, _ = expand(SweepSpec.model_validate_json(path.read_text()), max_trials=10**9)
        picked = configs[:: max(1, len(configs) // per_spec)][:per_spec]
        for c in picked:
            varied = " ".join(f"{k}={c.params[k]}" for k in sorted(c.params)
                              if len({str(o.params.get(k)) for o in configs}) > 1)
            cells.append(Cell(f"{path.stem} {varied}", c.env, c.algorithm, c.params, c.steps))
    return cells


class Runner:
    """A process of one copy of core, running the trials it is sent."""

    def __init__(self, core_parent: Path, cache: str) -> None:
        env = {**os.environ, "PYTHONPATH": str(core_parent), "NUMBA_CACHE_DIR": cache}
        self.proc = subprocess.Popen([sys.executable, "-c", SERVE], env=env, cwd=core_parent, text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE)

    def seconds(self, cell: Cell, steps: int, seed: int) -> float | None:
        assert self.proc.stdin and self.proc.stdout
        self.proc.stdin.write(json.dumps([cell.env, cell.algorithm, cell.params, steps, seed]) + "\n")
        self.proc.stdin.flush()
        return json.loads(self.proc.stdout.readline())

    def close(self) -> None:
        assert self.proc.stdin
        self.proc.stdin.close()
        self.proc.wait()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("base", type=Path, help="a folder holding the other copy's core/")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--cells", help="ENV:ALGORITHM,... (default: every environment and algorithm)")
    parser.add_argument("--spec", type=Path, action="append", help="time this sweep's own configurations instead")
    parser.add_argument("--configs", type=int, default=3, help="configurations of each --spec (default 3)")
    args = parser.parse_args()
    cells = spec_cells(args.spec, args.configs) if args.spec else default_cells(args.cells)
    with tempfile.TemporaryDirectory() as here_cache, tempfile.TemporaryDirectory() as base_cache:
        here, base = Runner(ROOT, here_cache), Runner(args.base.resolve(), base_cache)
        for cell in cells:  # compile (or fail: a cell the other copy does not have)
            here.seconds(cell, 10, 0)
            base.seconds(cell, 10, 0)
        times: list[tuple[list[float], list[float]]] = [([], []) for _ in cells]
        for r in range(args.rounds):
            for cell, (mine, theirs) in zip(cells, times, strict=True):
                order = (here, base) if r % 2 == 0 else (base, here)
                for runner in order:
                    s = runner.seconds(cell, cell.steps, r)
                    if s is not None:
                        (theirs if runner is base else mine).append(cell.steps / s)
        here.close()
        base.close()
    print(f"machine: {os.cpu_count()} CPUs, {os.uname().machine}, Python {sys.version.split()[0]}; "
          f"{args.rounds} rounds, medians of steps per second")
    width = max(len(cell.label) for cell in cells)
    print(f"{'cell':{width}s} {'this':>12s} {'base':>12s} {'this/base':>10s}")
    for cell, (mine, theirs) in zip(cells, times, strict=True):
        m = statistics.median(mine)
        t = statistics.median(theirs) if theirs else None
        print(f"{cell.label:{width}s} {m:12,.0f} {f'{t:,.0f}' if t else '-':>12s}"
              f" {f'{m / t:.3f}' if t else '-':>10s}")


if __name__ == "__main__":
    main()
