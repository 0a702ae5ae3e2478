"""Many concurrent readers against a live `mlsweep serve` while a sweep runs, on loopback.

    .venv/bin/python bench/bench_load.py                       # SQLite; 50 and 200 clients
    .venv/bin/python bench/bench_load.py --db postgresql://postgres@127.0.0.1:5432/mlsweep_bench
    .venv/bin/python bench/bench_load.py --clients 50 --seconds 30 --no-sweep

What a dashboard and a few scripts read -- a finished sweep's results, a page of its trials,
its significance table and curves, the sweep list, a sweep's progress, ``/health`` -- by N
clients at once (asyncio + httpx, one connection each, a 30 s timeout), each sending its next
request when the last one is answered. Prints requests per second, p50/p99 latency and errors
per endpoint, and how much the running sweep slowed: its trials finished per second under
load against the same span without it.
"""

import argparse
import asyncio
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
# a finished sweep to read: cp-trace's grid at 3,000 steps (9 configurations x 30 seeds)
READ_SPEC = {"name": "read me", "env": "cartpole", "algorithm": "double_ac", "steps": 3000, "seeds": 30,
             "grid": {"lambda_w": [0.9375, 0.75, 0.0], "lambda_theta": [0.9375, 0.75, 0.0]}, "curve_points": 50}
# a sweep that keeps both CPUs busy for the whole run (0.3-0.5 s trials)
RUN_SPEC = {"name": "running", "env": "mountaincar", "algorithm": "catv", "steps": 200_000, "seeds": 2000,
            "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def start_service(db: str) -> tuple[subprocess.Popen, str]:
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "service.cli", "serve", "--db", db, "--port", str(port)],
                            cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline:
        try:
            if httpx.get(url + "/health", timeout=2).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            time.sleep(0.5)
    proc.kill()
    raise SystemExit("the service did not start")


def wait_done(url: str, sid: int) -> None:
    while httpx.get(f"{url}/sweeps/{sid}", timeout=30).json()["status"] != "done":
        time.sleep(0.5)


def done_count(url: str, sid: int) -> int:
    return int(httpx.get(f"{url}/sweeps/{sid}", timeout=60).json()["progress"]["done"])


async def get(reader: asyncio.StreamReader, writer: asyncio.StreamWriter, path: str) -> int:
    """One GET on a kept-alive connection; its status. A hand-written HTTP/1.1 exchange: a
    full client library costs as much CPU per request as the service does, on the same CPUs."""
    writer.write(f"GET {path} HTTP/1.1\r\nHost: bench\r\n\r\n".encode())
    await writer.drain()
    head = await reader.readuntil(b"\r\n\r\n")
    status = int(head.split(b" ", 2)[1])
    length = next(int(line.split(b":", 1)[1]) for line in head.split(b"\r\n")
                  if line.lower().startswith(b"content-length:"))
    await reader.readexactly(length)
    return status


async def client_loop(port: int, paths: list[str], offset: int, stop_at: float,
                      out: dict[str, list[tuple[float, int]]]) -> None:
    """One client: its next request when the last is answered, 30 s at most each."""
    connection = None
    i = offset
    while time.monotonic() < stop_at:
        path = paths[i % len(paths)]
        i += 1
        start = time.monotonic()
        try:
            if connection is None:
                connection = await asyncio.wait_for(asyncio.open_connection("127.0.0.1", port), 30)
            status = await asyncio.wait_for(get(*connection, path), 30)
        except (TimeoutError, OSError, asyncio.IncompleteReadError, ValueError, StopIteration):
            status = 0  # a timeout, a refused or broken connection: an error, and a new connection
            if connection is not None:
                connection[1].close()
            connection = None
        out.setdefault(path.split("?")[0], []).append((time.monotonic() - start, status))
    if connection is not None:
        connection[1].close()


def run_load(url: str, paths: list[str], clients: int, seconds: float) -> dict[str, list[tuple[float, int]]]:
    out: dict[str, list[tuple[float, int]]] = {}
    stop_at = time.monotonic() + seconds
    port = int(url.rsplit(":", 1)[1])

    async def main() -> None:
        await asyncio.gather(*(client_loop(port, paths, k, stop_at, out) for k in range(clients)))

    asyncio.run(main())
    return out


def quantile(xs: list[float], q: float) -> float:
    return statistics.quantiles(xs, n=100, method="inclusive")[int(q * 100) - 1] if len(xs) > 1 else xs[0]


def report(out: dict[str, list[tuple[float, int]]], seconds: float) -> str:
    lines = [f"  {'endpoint':32} {'req/s':>8} {'p50 ms':>8} {'p99 ms':>8} {'errors':>7}"]
    every = [x for rows in out.values() for x in rows]
    for name, rows in sorted(out.items()) + [("all", every)]:
        latencies = [t for t, _ in rows]
        errors = sum(1 for _, s in rows if s != 200)
        lines.append(f"  {name:32} {len(rows) / seconds:8.1f} {1000 * quantile(latencies, 0.5):8.1f} "
                     f"{1000 * quantile(latencies, 0.99):8.1f} {errors:7d}")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--db", help="database URL (default: a new SQLite file)")
    ap.add_argument("--clients", type=int, action="append", help="concurrent clients (repeatable; default 50, 200)")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--no-sweep", action="store_true", help="read with no sweep running")
    args = ap.parse_args()
    db = args.db or f"sqlite:///{tempfile.mkdtemp()}/load.db"
    if db.startswith("postgresql"):  # start from an empty database of its own
        from sqlalchemy import create_engine, text
        from sqlalchemy.engine import make_url
        name = make_url(db).database
        admin = create_engine(make_url(db).set(database="postgres", drivername="postgresql+psycopg"),
                              isolation_level="AUTOCOMMIT")
        with admin.connect() as conn:
            conn.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
            conn.execute(text(f'CREATE DATABASE "{name}"'))
        admin.dispose()
    proc, url = start_service(db)
    try:
        read_id = httpx.post(url + "/sweeps", json=READ_SPEC, timeout=60).json()["id"]
        wait_done(url, read_id)
        paths = [f"/sweeps/{read_id}/results", f"/sweeps/{read_id}/trials?limit=100",
                 f"/sweeps/{read_id}/significance", f"/sweeps/{read_id}/curves", f"/sweeps/{read_id}",
                 "/sweeps?limit=50", "/health"]
        run_id = None
        if not args.no_sweep:
            run_id = httpx.post(url + "/sweeps", json=RUN_SPEC, timeout=60).json()["id"]
            paths.append(f"/sweeps/{run_id}")
            time.sleep(10)  # the sweep under way
        print(f"{os.cpu_count()} CPUs; {db.split('@')[-1].split('///')[-1]}; "
              f"{'a sweep running' if run_id else 'no sweep running'}; {args.seconds:g} s per load")
        for clients in args.clients or [50, 200]:
            if run_id:
                before = done_count(url, run_id)
                time.sleep(args.seconds / 2)
                quiet_rate = (done_count(url, run_id) - before) / (args.seconds / 2)
                before = done_count(url, run_id)
            out = run_load(url, paths, clients, args.seconds)
            print(f"\n{clients} clients:\n{report(out, args.seconds)}")
            if run_id:
                loaded_rate = (done_count(url, run_id) - before) / args.seconds
                print(f"  the sweep: {quiet_rate:.2f} trials/s alone, {loaded_rate:.2f} under load "
                      f"({loaded_rate / quiet_rate:.2f}x)")
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(60)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
