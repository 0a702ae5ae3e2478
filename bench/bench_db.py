"""Enqueue a 100,000-trial sweep, claim from it, and query its summary, on SQLite and PostgreSQL.

    .venv/bin/python bench/bench_db.py [--pg postgresql://postgres@127.0.0.1:5432/mlsweep_bench]

Run by hand, not in CI.  The PostgreSQL database is created if missing and emptied.
"""

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import psycopg
from sqlalchemy import text, update

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from service.store import queue, results  # noqa: E402
from service.store.engine import make_engine, make_sessionmaker, session_scope  # noqa: E402
from service.store.migrate import upgrade  # noqa: E402
from service.store.models import Trial, TrialStatus  # noqa: E402
from service.store.specs import SweepSpec, expand  # noqa: E402

# 1,000 configurations x 100 seeds
SPEC = SweepSpec(name="bench", env="cartpole", algorithm="double_ac", steps=10_000, seeds=100,
                 grid={"alpha_r": [1e-4 * (i + 1) for i in range(40)],
                       "alpha_w": [1e-4 * (i + 1) for i in range(25)]})


def timed(fn):  # type: ignore[no-untyped-def]
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def bench(url: str, label: str) -> None:
    upgrade(url)
    sessions = make_sessionmaker(make_engine(url))
    configs, seeds = expand(SPEC, max_trials=200_000)

    def enqueue() -> int:
        with session_scope(sessions) as session:
            return queue.enqueue_sweep(session=session, name=SPEC.name, spec=SPEC.model_dump(mode="json"),
                                       configs=configs, seeds=seeds).id

    sweep_id, t_enqueue = timed(enqueue)
    _, t_topup = timed(enqueue)  # the same sweep again: every trial exists already

    def claim() -> int:
        with session_scope(sessions) as session:
            return len(queue.claim_pending_trials(session=session, worker="bench", limit=100, lease_seconds=60))

    claims = [timed(claim)[1] for _ in range(20)]
    with session_scope(sessions) as session:  # pretend every trial ran
        session.execute(update(Trial).values(status=TrialStatus.done, total_return=-(Trial.id % 97),
                                             events=Trial.id % 97))

    def summary() -> int:
        with session_scope(sessions) as session:
            return len(results.summaries(session=session, sweep_id=sweep_id))

    times = [timed(summary)[1] for _ in range(5)]
    print(f"{label:10s} enqueue 100,000 trials {t_enqueue:6.2f} s | same sweep again (reused) {t_topup:6.2f} s"
          f" | claim 100 (median of 20) {statistics.median(claims) * 1000:6.1f} ms"
          f" | summary of 1,000 configs (median of 5) {statistics.median(times):6.3f} s")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--pg", default="postgresql://postgres@127.0.0.1:5432/mlsweep_bench")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        bench(f"sqlite:///{tmp}/bench.db", "SQLite")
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
