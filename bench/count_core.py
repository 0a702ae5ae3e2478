"""Instructions and L1 data-cache misses per step of a trial, counted by valgrind's callgrind.

    .venv/bin/python bench/count_core.py [ENV ALGORITHM] [--seed S] [--steps N] [--core DIR] [--functions]

Times on a shared machine move by 5-10 % from run to run; callgrind's counts are the same for
the same code and inputs whatever else the machine is doing, so they tell a 2 % change apart.
They are not times: a change that saves instructions can still cost cache misses (both are
printed), and an atomic operation counts as one instruction but takes ~20 cycles, so the
calls of numba's reference counting (NRT_incref/NRT_decref, atomic) are printed too (see
core/compiled.py).  Confirm a gain with the benchmark, side by side.  The trial runs at the thesis'
trace decays (as in bench_core.py) in a child under callgrind, which compiles (or loads its
cache) uninstrumented and is then counted over two trials of the same seed, N and 2N steps
long: their difference is the cost of N steps, without the set-up.  ``--core DIR`` counts
another copy of the package (DIR holds its ``core/``), e.g. the last commit's, from
``git archive HEAD core | tar -x -C DIR``.  ``--functions`` also splits the instructions among
core's compiled functions (an inlined helper counts as its caller), from callgrind's count per
instruction and the functions' addresses (as ``bench/profile_core.py`` finds them, compiling afresh:
a few minutes under valgrind).  Needs valgrind (callgrind_control).
"""

import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EVENTS = ("Ir", "D1mr", "D1mw")
REFCOUNTS = ("NRT_incref", "NRT_decref")


def child(env: str, algorithm: str, seed: int, steps: int, signals: Path, functions: bool) -> None:
    """Warm up, then run the two counted trials, each after its 'go' signal."""
    import core  # the one --core names: it comes first on PYTHONPATH
    from bench.bench_core import thesis_params

    core.run_trial(env, algorithm, thesis_params(env), 10, seed, 1)
    if functions:
        from bench.profile_core import write_function_table

        write_function_table(signals)
    from numba.core.runtime import nrt

    (signals / "refcount-addresses").write_text(
        " ".join(f"{nrt.rtsys.library.get_pointer_to_function(f):x}" for f in REFCOUNTS))
    for length in (steps, 2 * steps):
        signal_and_wait(signals, f"ready-{length}", f"go-{length}")
        core.run_trial(env, algorithm, thesis_params(env), length, seed, 1)
    signal_and_wait(signals, "finished", "exit")  # the interpreter's exit is not counted


def signal_and_wait(signals: Path, signal: str, answer: str) -> None:
    (signals / signal).touch()
    while not (signals / answer).exists():
        time.sleep(0.05)


def totals(dump: Path) -> dict[str, int]:
    """The event totals of a callgrind dump file."""
    header = re.search(r"^events: (.*)$", dump.read_text(), re.M)
    summary = re.search(r"^(?:summary|totals): (.*)$", dump.read_text(), re.M)
    if not header or not summary:
        raise SystemExit(f"no totals in {dump}")
    return dict(zip(header.group(1).split(), map(int, summary.group(1).split()), strict=False))


def calls_to(dump: Path, addresses: set[str]) -> int:
    """Calls counted in a callgrind dump to the functions at ``addresses`` (hex, no 0x)
    -- numba's compiled code has no symbols, so callgrind names it by address."""
    names: dict[str, str] = {}
    target = ""
    total = 0
    for line in dump.read_text().splitlines():
        if m := re.match(r"c?fn=\((\d+)\)(?: (.*))?$", line):
            if m.group(2):
                names[m.group(1)] = m.group(2)
            if line.startswith("cfn="):
                target = names.get(m.group(1), "").removeprefix("0x").lstrip("0")
        elif line.startswith("calls=") and target in addresses:
            total += int(line.split("=")[1].split()[0])
    return total


def instruction_counts(dump: Path) -> collections.Counter[int]:
    """Ir per instruction address of a dump written with --dump-instr=yes --compress-pos=no (the
    line after a ``calls=`` line is the call's inclusive cost, counted where the callee runs)."""
    counts: collections.Counter[int] = collections.Counter()
    n_positions, column, call_cost = 1, 1, False
    for line in dump.read_text().splitlines():
        if line.startswith("positions:"):
            n_positions = len(line.split()) - 1
        elif line.startswith("events:"):
            column = n_positions + line.split()[1:].index("Ir")
        elif line.startswith("calls="):
            call_cost = True
        elif line.startswith("0x"):
            if not call_cost:
                parts = line.split()
                counts[int(parts[0], 16)] += int(parts[column]) if len(parts) > column else 0
            call_cost = False
    return counts


def function_shares(dumps: list[Path], table_file: Path, steps: int) -> list[tuple[str, float]]:
    """Instructions per step of each compiled function (the second trial's less the first's)."""
    if str(ROOT) not in sys.path:
        sys.path.append(str(ROOT))  # after the core that --core names, which the child counts
    from bench.profile_core import function_of

    table = [line.split(" ", 2) for line in table_file.read_text().splitlines()]
    starts = [int(a) for a, _, _ in table]
    first, second = (instruction_counts(d) for d in dumps)
    shares: collections.Counter[str] = collections.Counter()
    for address in set(first) | set(second):
        shares[function_of(table, starts, address) or "(not compiled by core: Python, NumPy, libm)"] += (
            second[address] - first[address])
    return [(name, n / steps) for name, n in shares.most_common() if abs(n / steps) >= 0.5]


def wait_for(path: Path, process: subprocess.Popen) -> None:  # type: ignore[type-arg]
    while not path.exists():
        if process.poll() is not None:
            raise SystemExit(f"the counted process ended early (exit {process.returncode})")
        time.sleep(0.2)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("env", nargs="?", default="mountaincar")
    parser.add_argument("algorithm", nargs="?", default="ac")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", type=int, default=10_000)
    parser.add_argument("--core", type=Path, default=ROOT, help="a folder holding the core/ to count")
    parser.add_argument("--functions", action="store_true", help="split the instructions among the functions")
    parser.add_argument("--child", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.env, args.algorithm, args.seed, args.steps, args.child, args.functions)
        return
    with tempfile.TemporaryDirectory() as tmp:
        signals = Path(tmp)
        out = signals / "callgrind.out"
        env = {**os.environ, "PYTHONPATH": f"{args.core.resolve()}{os.pathsep}{ROOT}"}
        if args.functions:  # code loaded from numba's cache has no object code to read the addresses from
            env["NUMBA_CACHE_DIR"] = str(signals / "cache")
        per_instruction = ["--dump-instr=yes", "--compress-pos=no"] if args.functions else []
        command = ["valgrind", "--tool=callgrind", "--instr-atstart=no", "--cache-sim=yes", *per_instruction,
                   f"--callgrind-out-file={out}", sys.executable, __file__, args.env, args.algorithm,
                   "--seed", str(args.seed), "--steps", str(args.steps), "--child", str(signals),
                   *(["--functions"] if args.functions else [])]
        process = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        control = ["callgrind_control", str(process.pid)]
        wait_for(signals / f"ready-{args.steps}", process)
        subprocess.run([*control, "--instr=on"], check=True, capture_output=True)
        for signal, answer in ((f"ready-{args.steps}", f"go-{args.steps}"),
                               (f"ready-{2 * args.steps}", f"go-{2 * args.steps}"), ("finished", "exit")):
            wait_for(signals / signal, process)
            if answer != f"go-{args.steps}":  # a trial is over: its counts
                subprocess.run([*control, "--dump"], check=True, capture_output=True)
            subprocess.run([*control, "--zero"], check=True, capture_output=True)
            (signals / answer).touch()
        if process.wait() != 0:
            raise SystemExit(f"the counted process failed (exit {process.returncode})")
        dumps = sorted(signals.glob("callgrind.out.*"), key=lambda p: int(p.suffix[1:]))
        if len(dumps) != 2:
            raise SystemExit(f"callgrind wrote {len(dumps)} dumps, not one per trial")
        counts = [totals(dump) for dump in dumps]
        per_step = {e: (counts[1].get(e, 0) - counts[0].get(e, 0)) / args.steps for e in EVENTS}
        addresses = set((signals / "refcount-addresses").read_text().split())
        refcounts = (calls_to(dumps[1], addresses) - calls_to(dumps[0], addresses)) / args.steps
        print(f"{args.env} {args.algorithm} seed {args.seed}, core from {args.core}: "
              + ", ".join(f"{per_step[e]:,.0f} {e}" for e in EVENTS)
              + f", {refcounts:,.1f} atomic reference counts per step")
        if args.functions:
            for name, per in function_shares(dumps, signals / "functions.txt", args.steps):
                print(f"{per:10,.0f} Ir a step  {100 * per / per_step['Ir']:5.1f} %  {name}")


if __name__ == "__main__":
    main()
