"""Where a trial's time goes, per compiled function: ``perf`` samples mapped to numba's code.

    .venv/bin/python bench/profile_core.py [SWEEP] [--specs DIR] [--steps N] [--config I] [--instructions FUNCTION]

Runs one full configuration of a sweep (``DIR/SWEEP.json``; by default specs/thesis/mc-epsilon;
``--config``: which of its configurations) under ``perf record`` and prints each
compiled function's share of the samples.  ``--instructions moved_committed_values`` also
prints that function's machine code with each instruction's share (a sample usually lands
just after the instruction that stalled).  perf does not know numba's functions: the trial
runs in a child process that compiles afresh (into a temporary cache) and writes the address
of every compiled function, so that the samples can be told apart.  Needs Linux ``perf`` and
``objdump`` (binutils).
"""

import argparse
import bisect
import collections
import ctypes
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def readable(mangled: str) -> str:
    """``_ZN4core6traces7move_toB3v51...`` -> ``core.traces.move_to``."""
    rest = mangled.split("_ZN", 1)[-1]
    parts = []
    while (m := re.match(r"(\d+)", rest)) and not rest.startswith("0"):
        n = int(m.group(1))
        parts.append(rest[len(m.group(1)):len(m.group(1)) + n])
        rest = rest[len(m.group(1)) + n:]
    return ".".join(parts) or mangled[:60]


def address_of(library, name: str) -> int:  # type: ignore[no-untyped-def]
    """Where an exported function of a compiled library is, or 0 for an internal one."""
    try:
        return int(library.get_pointer_to_function(name) or 0)
    except Exception:  # noqa: BLE001 (numba raises several kinds for an internal name)
        return 0


def child(spec_file: Path, index: int, steps: int, out: Path) -> None:
    """Compile, write every function's address (and code, for --instructions), run the trial."""
    import core
    from service.store.specs import SweepSpec, expand

    spec = SweepSpec.model_validate_json(spec_file.read_text())
    config = expand(spec, max_trials=10**9)[0][index]
    core.run_trial(config.env, config.algorithm, config.params, 10, 0, 1)
    write_function_table(out, code=True)
    own = {k: config.params[k] for k in [*spec.params, *spec.grid]}
    print(f"{spec_file.stem} configuration {index}: {config.algorithm} on {config.env}, {own}", flush=True)
    result = core.run_trial(config.env, config.algorithm, config.params, steps, 0, 10)
    print(f"{steps:,} steps in {result.seconds:.2f} s: {1e6 * result.seconds / steps:.2f} us per step")


def write_function_table(out: Path, code: bool = False) -> None:
    """``out/functions.txt``: the address, size and name of every compiled function of core loaded
    in this process (with ``code``, each one's machine code beside it, ``ADDRESS.bin``)."""
    from numba.core.registry import CPUDispatcher

    functions: dict[int, tuple[int, str]] = {}  # address: (size, name)
    libraries = {id(o.library): o.library for name, m in list(sys.modules.items()) if name.startswith("core")
                 for v in vars(m).values() if isinstance(v, CPUDispatcher) for o in v.overloads.values()}
    for library in libraries.values():
        # the library's object code lists every function, inlined callees' copies too, with sizes
        (out / "lib.o").write_bytes(library._get_compiled_object())  # noqa: SLF001 (no public way)
        symbols = subprocess.run(["objdump", "-t", str(out / "lib.o")], capture_output=True, text=True,
                                 check=True).stdout
        local = [(int(p[0], 16), int(p[4], 16), p[5]) for p in map(str.split, symbols.splitlines())
                 if len(p) == 6 and p[2] == "F" and p[3] == ".ltext"]
        base = next((address - offset for offset, _, name in local
                     if (address := address_of(library, name))), None)
        if base is not None:
            for offset, size, name in local:
                functions[base + offset] = (size, readable(name))
    functions.update(refcount_functions())
    with open(out / "functions.txt", "w") as f:
        for address, (size, name) in sorted(functions.items()):
            f.write(f"{address} {size} {name}\n")
            if code:
                (out / f"{address}.bin").write_bytes(ctypes.string_at(address, size))


def function_of(table: list[list[str]], starts: list[int], ip: int) -> str | None:
    """The name of the function of ``functions.txt`` (``table``, its ``starts``) that holds ``ip``."""
    i = bisect.bisect_right(starts, ip) - 1
    return table[i][2] if i >= 0 and ip < starts[i] + int(table[i][1]) else None


def refcount_functions() -> dict[int, tuple[int, str]]:
    """numba's reference counting, NRT_incref and NRT_decref (atomic operations, ~20 cycles
    each): a library of its own, whose object code numba does not keep, so each is taken to
    end where the next begins (at most 64 bytes; they are a few instructions long)."""
    from numba.core.runtime import nrt

    starts = sorted((nrt.rtsys.library.get_pointer_to_function(name), name) for name in ("NRT_incref", "NRT_decref"))
    ends = [a for a, _ in starts[1:]] + [starts[-1][0] + 64]
    return {a: (min(end - a, 64), f"numba.{name} (reference counting)")
            for (a, name), end in zip(starts, ends, strict=True)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", nargs="?", default="mc-epsilon")
    parser.add_argument("--specs", type=Path, default=ROOT / "specs" / "thesis", help="the folder of SWEEP.json")
    parser.add_argument("--steps", type=int, default=1_000_000)
    parser.add_argument("--config", type=int, default=0, help="which of the sweep's configurations")
    parser.add_argument("--instructions", metavar="FUNCTION", help="annotate this function's machine code")
    parser.add_argument("--child", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.specs / f"{args.sweep}.json", args.config, args.steps, args.child)
        return
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        env = {**os.environ, "NUMBA_CACHE_DIR": str(out / "cache")}
        subprocess.run(["perf", "record", "-q", "-F", "5000", "-o", str(out / "perf.data"), sys.executable,
                        __file__, args.sweep, "--specs", str(args.specs.resolve()), "--steps", str(args.steps),
                        "--config", str(args.config), "--child", str(out)], env=env, check=True)
        script = subprocess.run(["perf", "script", "-i", str(out / "perf.data"), "-F", "ip,dso"],
                                capture_output=True, text=True, check=True).stdout
        table = [line.split(" ", 2) for line in (out / "functions.txt").read_text().splitlines()]
        starts = [int(a) for a, _, _ in table]
        shares: collections.Counter[str] = collections.Counter()
        hits: collections.Counter[int] = collections.Counter()
        for line in script.splitlines():
            ip_text, _, dso = line.strip().partition(" ")
            if "JIT" not in dso and "perf-" not in dso:
                continue  # compiling, Python, NumPy's generator: not the trial's own code
            ip = int(ip_text, 16)
            if (name := function_of(table, starts, ip)) is not None:
                shares[name] += 1
                hits[ip] += 1
        total = sum(shares.values())
        print(f"\nshare of the samples in compiled code ({total:,})")
        for name, n in shares.most_common(20):
            print(f"{100 * n / total:6.1f} %  {name}")
        if args.instructions:
            annotate(out, table, hits, args.instructions)


def annotate(out: Path, table: list[list[str]], hits: collections.Counter[int], wanted: str) -> None:
    for a, size, name in table:
        if not name.endswith(wanted):
            continue
        start, n = int(a), sum(v for ip, v in hits.items() if int(a) <= ip < int(a) + int(size))
        if not n:
            continue
        print(f"\n{name} ({n:,} samples)")
        listing = subprocess.run(["objdump", "-D", "-b", "binary", "-mi386:x86-64", "--no-show-raw-insn",
                                  f"--adjust-vma={start}", str(out / f"{a}.bin")],
                                 capture_output=True, text=True, check=True).stdout
        for line in listing.splitlines():
            if m := re.match(r"\s*([0-9a-f]+):\s*(.*)", line):
                ip = int(m.group(1), 16)
                share = f"{100 * hits[ip] / n:5.1f} %" if hits[ip] else " " * 7
                print(f"{share} {ip - start:6d}: {m.group(2)}")


if __name__ == "__main__":
    main()
