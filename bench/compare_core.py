"""Speed of this checkout's core.run_trial side by side with another copy of core, cell by cell.

    git archive HEAD~1 core | tar -x -C /tmp/base     # the copy to compare with
    .venv/bin/python bench/compare_core.py /tmp/base [--rounds 7] [--cells pendulum:catv,acrobot:catv]

Two long-lived processes, one per copy (each with its own numba cache), take turns trial by
trial, alternating which goes first, so that both see the same machine at the same time;
the medians of their steps per second and the ratio are printed for each environment and
algorithm, at the thesis' trace decays (as in bench_core.py).  Cells that the other copy
does not know are timed for this one only.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_core import thesis_params  # noqa: E402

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


class Runner:
    """A process of one copy of core, running the trials it is sent."""

    def __init__(self, core_parent: Path, cache: str) -> None:
        env = {**os.environ, "PYTHONPATH": str(core_parent), "NUMBA_CACHE_DIR": cache}
        self.proc = subprocess.Popen([sys.executable, "-c", SERVE], env=env, cwd=core_parent, text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE)

    def seconds(self, env: str, algorithm: str, steps: int, seed: int) -> float | None:
        assert self.proc.stdin and self.proc.stdout
        self.proc.stdin.write(json.dumps([env, algorithm, thesis_params(env), steps, seed]) + "\n")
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
    args = parser.parse_args()
    cells = [(env, algorithm) for env in STEPS for algorithm in ("ac", "catv", "double_ac")]
    if args.cells:
        wanted = [tuple(cell.split(":", 1)) for cell in args.cells.split(",")]
        if unknown := [c for c in wanted if c not in cells]:
            parser.error(f"unknown cells {unknown}; known: {cells}")
        cells = wanted  # type: ignore[assignment]
    with tempfile.TemporaryDirectory() as here_cache, tempfile.TemporaryDirectory() as base_cache:
        here, base = Runner(ROOT, here_cache), Runner(args.base.resolve(), base_cache)
        for env, algorithm in cells:  # compile (or fail: a cell the other copy does not have)
            here.seconds(env, algorithm, 10, 0)
            base.seconds(env, algorithm, 10, 0)
        times: dict[tuple[str, str], tuple[list[float], list[float]]] = {c: ([], []) for c in cells}
        for r in range(args.rounds):
            for env, algorithm in cells:
                order = (here, base) if r % 2 == 0 else (base, here)
                for runner in order:
                    s = runner.seconds(env, algorithm, STEPS[env], r)
                    if s is not None:
                        times[(env, algorithm)][runner is base].append(STEPS[env] / s)
        here.close()
        base.close()
    print(f"machine: {os.cpu_count()} CPUs, {os.uname().machine}, Python {sys.version.split()[0]}; "
          f"{args.rounds} rounds, medians of steps per second")
    print(f"{'env':12s} {'algorithm':10s} {'this':>12s} {'base':>12s} {'this/base':>10s}")
    for env, algorithm in cells:
        mine, theirs = times[(env, algorithm)]
        m = statistics.median(mine)
        t = statistics.median(theirs) if theirs else None
        print(f"{env:12s} {algorithm:10s} {m:12,.0f} {f'{t:,.0f}' if t else '-':>12s}"
              f" {f'{m / t:.3f}' if t else '-':>10s}")


if __name__ == "__main__":
    main()
