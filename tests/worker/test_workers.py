"""Separate `mlsweep worker` processes sharing one PostgreSQL database with an API process."""

import os
import subprocess
import sys

import httpx
import pytest
from sqlalchemy import text

from service.store.engine import make_engine
from tests.support import TABLES, free_port, kill_group, start_service, wait_done, wait_for_line

pytestmark = [pytest.mark.ray, pytest.mark.postgres, pytest.mark.slow]




def test_two_workers_and_an_api_run_a_sweep_claiming_nothing_twice(pg_database):
    engine = make_engine(pg_database)
    with engine.begin() as conn:
        conn.execute(text(f"TRUNCATE {TABLES} RESTART IDENTITY CASCADE"))
    env = {**os.environ, "MLSWEEP_DB": pg_database, "MLSWEEP_LEASE_SECONDS": "30"}
    api, url = start_service(pg_database, free_port(), extra=["--no-dispatcher"])
    workers = [subprocess.Popen([sys.executable, "-m", "service.cli", "worker"], env=env, start_new_session=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    try:
        for w in workers:  # both are connected and dispatching before the sweep arrives
            wait_for_line(w, "dispatching")
        spec = {"name": "shared", "env": "cartpole", "algorithm": "catv", "steps": 3000, "seeds": 12,
                "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}
        sid = httpx.post(url + "/sweeps", json=spec).json()["id"]
        final = wait_done(lambda p: httpx.get(url + p), sid, timeout=300)
        trials = httpx.get(f"{url}/sweeps/{sid}/trials").json()["trials"]
    finally:
        for p in [api, *workers]:
            kill_group(p)
    assert final["status"] == "done" and len(trials) == 24
    assert all(t["attempts"] == 1 for t in trials)  # nobody claimed a trial another one had
    with engine.connect() as conn:
        workers_used = conn.execute(text("SELECT count(DISTINCT worker) FROM trial")).scalar()
    engine.dispose()
    assert workers_used == 2  # both took part
