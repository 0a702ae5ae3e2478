"""A million-trial sweep (10,000 configurations x 100 seeds) on SQLite and PostgreSQL:
enqueue it, claim batches as the dispatcher does, record batches of results, then its
summary and its bounded significance table, with the time and the peak memory of each.

    .venv/bin/python bench/bench_db.py [--pg postgresql://postgres@127.0.0.1:5432/mlsweep_bench]
                                       [--only sqlite|postgres]

Run by hand, not in CI. Each database is measured in a process of its own, so that a peak
resident set size belongs to one database; the peak printed after a stage is the process'
peak so far (it never falls). The PostgreSQL database is created if missing and emptied.
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psycopg
from sqlalchemy import text, update

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from core.costs import CostModel  # noqa: E402
from core.trial import TrialResult  # noqa: E402
from service.store import queue, results  # noqa: E402
from service.store.engine import make_engine, make_sessionmaker, session_scope  # noqa: E402
from service.store.migrate import upgrade  # noqa: E402
from service.store.models import Trial, TrialStatus  # noqa: E402
from service.store.specs import SweepSpec, expand  # noqa: E402
from worker.dispatcher import MAX_CLAIM, Dispatcher  # noqa: E402

SPEC = SweepSpec(name="bench", env="cartpole", algorithm="double_ac", steps=10_000, seeds=100, curve_points=20,
                 grid={"alpha_r": [1e-5 * (i + 1) for i in range(100)],
                       "alpha_w": [1e-5 * (i + 1) for i in range(100)]})
BATCH = Dispatcher.max_batch  # results recorded per transaction: the largest task


def peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def timed(fn):  # type: ignore[no-untyped-def]
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def bench(url: str, label: str) -> None:
    upgrade(url)
    sessions = make_sessionmaker(make_engine(url))
    configs, seeds = expand(SPEC, max_trials=2_000_000)
    n = len(configs) * len(seeds)
    lines = []

    def report(what: str, seconds: float) -> None:
        lines.append(f"{label:10s} {what:58s} {seconds:8.3f} s   peak {peak_mib():7.0f} MiB")
        print(lines[-1], flush=True)

    def enqueue() -> int:
        with session_scope(sessions) as session:
            return queue.enqueue_sweep(session=session, name=SPEC.name, spec=SPEC.model_dump(mode="json"),
                                       configs=configs, seeds=seeds).id

    sweep_id, t = timed(enqueue)
    report(f"enqueue {n:,} trials ({len(configs):,} configurations)", t)
    _, t = timed(enqueue)
    report("the same sweep again (every trial reused)", t)

    def claim(limit: int) -> list[queue.ClaimedTrial]:
        with session_scope(sessions) as session:
            return queue.claim_pending_trials(session=session, worker="bench", limit=limit, lease_seconds=60)

    # what a dispatcher holds for these trials on this machine (it claims up to that many at once),
    # the largest task and the largest claim
    dispatcher = Dispatcher(sessions)
    held = dispatcher.holding(round(dispatcher.in_flight_per_cpu * (os.cpu_count() or 1)),
                              CostModel().estimate(SPEC.env, SPEC.algorithm, SPEC.steps))
    for size, what in ((held, "a dispatcher's holding here"), (BATCH, "the largest task"),
                       (MAX_CLAIM, "the largest claim")):
        times = [timed(lambda s=size: claim(s))[1] for _ in range(10)]
        report(f"claim {size:,}: {what} (median of 10)", statistics.median(times))
    claimed = claim(BATCH * 10)
    curve = np.linspace(-1, 0, SPEC.curve_points)

    def record(batch: list[queue.ClaimedTrial]) -> None:
        with session_scope(sessions) as session:  # as the dispatcher's _record: results, then the status
            queue.record_results(session=session, results=[
                (c.trial_id, TrialResult(-float(c.seed), c.seed % 7, curve, SPEC.steps, 0.01, 0.01), "node")
                for c in batch])
            queue.refresh_sweep_status(session=session, sweep_id=sweep_id)

    times = [timed(lambda k=k: record(claimed[k * BATCH:(k + 1) * BATCH]))[1] for k in range(10)]
    report(f"record {BATCH} results and the sweep's status (median of 10)", statistics.median(times))
    with session_scope(sessions) as session:  # pretend every other trial ran
        session.execute(update(Trial).where(Trial.status != TrialStatus.done).values(
            status=TrialStatus.done, total_return=-(Trial.id % 97), events=Trial.id % 97))
        if url.startswith("postgresql"):
            # a million results arrive over hours, not in one statement, and autovacuum's ANALYZE
            # follows them; without it the planner, still counting no done trial, joins by index
            session.execute(text("ANALYZE trial"))

    def summary() -> int:
        with session_scope(sessions) as session:
            return len(results.summaries(session=session, sweep_id=sweep_id))

    times = [timed(summary)[1] for _ in range(3)]
    report(f"summary of {len(configs):,} configurations (median of 3)", statistics.median(times))

    def top(k: int) -> int:
        with session_scope(sessions) as session:
            return len(results.significance(session=session, sweep_id=sweep_id, top=k))

    for k in (10, 100):
        times = [timed(lambda k=k: top(k))[1] for _ in range(3)]
        report(f"significance of the top {k} ({k * (k - 1) // 2:,} pairs; median of 3)", statistics.median(times))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--pg", default="postgresql://postgres@127.0.0.1:5432/mlsweep_bench")
    parser.add_argument("--only", choices=["sqlite", "postgres"], help="measure one database (in this process)")
    args = parser.parse_args()
    if args.only is None:  # each database in a process of its own: its own peak memory
        for which in ("sqlite", "postgres"):
            subprocess.run([sys.executable, __file__, "--pg", args.pg, "--only", which], check=True)
        return
    if args.only == "sqlite":
        with tempfile.TemporaryDirectory() as tmp:
            bench(f"sqlite:///{tmp}/bench.db", "SQLite")
        return
    server, name = args.pg.rsplit("/", 1)
    with psycopg.connect(f"{server}/postgres", autocommit=True) as conn:
        if not conn.execute("SELECT 1 FROM pg_database WHERE datname = %s", (name,)).fetchone():
            conn.execute(f'CREATE DATABASE "{name}"')
    engine = make_engine(args.pg)
    with engine.begin() as conn:
        conn.execute(text("DROP SCHEMA public CASCADE"))
        conn.execute(text("CREATE SCHEMA public"))
    engine.dispose()
    bench(args.pg, "PostgreSQL")


if __name__ == "__main__":
    main()
