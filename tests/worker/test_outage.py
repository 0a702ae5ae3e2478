"""The database goes away mid-sweep and comes back: PostgreSQL restarted, and stopped for 30 s;
an SQLite file held by another writer for 30 s. The API answers 503 naming the problem while
it cannot reach the database (never a 500 or a hang), the dispatcher keeps the results it could
not store and stores them when it can, and the sweep ends with every (configuration, seed)
stored exactly once, equal to ``core.run_trial``."""

import os
import shutil
import subprocess
import sys
import time

import pytest
from sqlalchemy import text

import core
from service.cli.main import embedded_service
from service.store.engine import make_engine
from tests.support import TABLES, wait_until

pytestmark = [pytest.mark.ray, pytest.mark.slow]

# 24 trials of about 0.6 s: 7 s on 2 CPUs, so that a restart of the server (1-3 s) after the first
# results ends with trials left to store (at 250,000 steps the sweep could end within the restart,
# and no result could come after it)
SPEC = {"name": "outage", "env": "mountaincar", "algorithm": "catv", "steps": 500_000, "seeds": 12,
        "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}
PG_VERSION = sorted(os.listdir("/etc/postgresql"))[0] if os.path.isdir("/etc/postgresql") else ""




def progress(client, sid) -> dict:
    r = client.get(f"/sweeps/{sid}")
    return r.json() if r.status_code == 200 else {"status": "unknown", "progress": {"done": -1}}


def pg_ctl(action: str) -> None:
    subprocess.run(["pg_ctlcluster", "--skip-systemctl-redirect", PG_VERSION, "main", action, *(
        ["-m", "fast"] if action in ("stop", "restart") else [])], check=True, capture_output=True)
    if action != "stop":
        wait_until("PostgreSQL answers again", lambda: subprocess.run(
            ["pg_isready", "-q", "-h", "127.0.0.1", "-p", "5432"]).returncode == 0, timeout=60)


def assert_every_trial_once_and_exact(client, sid) -> None:
    final = client.get(f"/sweeps/{sid}").json()
    trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    assert final["status"] == "done" and final["progress"]["done"] == 24, final
    assert len(trials) == 24 and len({(t["config_id"], t["seed"]) for t in trials}) == 24
    # no result was lost and run again: what finished during the outage was kept and stored
    assert all(t["attempts"] == 1 for t in trials), [t["attempts"] for t in trials]
    for t in trials:
        local = core.run_trial(SPEC["env"], SPEC["algorithm"], t["params"], SPEC["steps"], t["seed"], 10)
        assert (t["total_return"], t["events"]) == (local.total_return, local.events), t


@pytest.mark.postgres
@pytest.mark.alone  # the server goes away for every test
@pytest.mark.skipif(not PG_VERSION or not shutil.which("pg_ctlcluster"),
                    reason="restarts the PostgreSQL server, which needs it local with pg_ctlcluster")
def test_postgres_restarted_then_stopped_for_30_s_mid_sweep(local_ray, pg_database, caplog):
    engine = make_engine(pg_database)
    with engine.begin() as conn:
        conn.execute(text(f"TRUNCATE {TABLES} RESTART IDENTITY CASCADE"))
    engine.dispose()
    with embedded_service(pg_database, lease_seconds=60) as client:
        sid = client.post("/sweeps", json=SPEC).json()["id"]
        wait_until("first results", lambda: progress(client, sid)["progress"]["done"] >= 2)
        try:
            pg_ctl("restart")
            done = progress(client, sid)["progress"]["done"]
            assert done < 24, "the sweep ended within the restart: no result was left to store after it"
            wait_until("results after the restart", lambda: progress(client, sid)["progress"]["done"] > done)
            pg_ctl("stop")
            for path in (f"/sweeps/{sid}", "/health", f"/sweeps/{sid}/results"):
                start = time.monotonic()
                r = client.get(path)
                assert r.status_code == 503 and "database is unreachable" in r.json()["detail"], r.text
                assert time.monotonic() - start < 15  # an answer, not a hang
            r = client.post("/sweeps", json={**SPEC, "name": "while down"})
            assert r.status_code == 503 and r.headers["retry-after"]
            time.sleep(30)
        finally:
            pg_ctl("start")
        wait_until("the sweep's end", lambda: progress(client, sid)["status"] == "done", timeout=300)
        assert_every_trial_once_and_exact(client, sid)
        assert [s["name"] for s in client.get("/sweeps").json()["sweeps"]] == ["outage"]  # nothing half-stored
    said = [r.getMessage() for r in caplog.records if r.name == "mlsweep.dispatcher"]
    assert any("does not answer" in m for m in said) and any("answers again" in m for m in said), said


HOLD = """
import sqlite3, sys, time
db = sqlite3.connect(sys.argv[1], isolation_level=None)
db.execute("BEGIN IMMEDIATE")
print("holding", flush=True)
time.sleep(float(sys.argv[2]))
db.execute("ROLLBACK")
"""


def test_sqlite_held_by_another_writer_for_30_s_mid_sweep(local_ray, tmp_path):
    path = tmp_path / "held.db"
    with embedded_service(f"sqlite:///{path}", lease_seconds=60) as client:
        sid = client.post("/sweeps", json=SPEC).json()["id"]
        wait_until("first results", lambda: progress(client, sid)["progress"]["done"] >= 2)
        holder = subprocess.Popen([sys.executable, "-c", HOLD, str(path), "30"], stdout=subprocess.PIPE, text=True)
        try:
            assert holder.stdout.readline().strip() == "holding"
            held_since = time.monotonic()
            # reads go on (WAL: a reader takes no lock) ...
            assert client.get(f"/sweeps/{sid}").status_code == 200
            assert client.get(f"/sweeps/{sid}/results").status_code == 200
            # ... and a write answers 503 after the API's busy wait, naming the problem
            start = time.monotonic()
            r = client.post("/sweeps", json={**SPEC, "name": "while held"})
            assert r.status_code == 503 and "database is busy" in r.json()["detail"], r.text
            assert time.monotonic() - start < 15
            done_while_held = progress(client, sid)["progress"]["done"]
            assert time.monotonic() - held_since < 30  # all of this while the lock was held
        finally:
            holder.wait(timeout=60)
        wait_until("the sweep's end", lambda: progress(client, sid)["status"] == "done", timeout=300)
        assert progress(client, sid)["progress"]["done"] > done_while_held
        assert_every_trial_once_and_exact(client, sid)
        assert [s["name"] for s in client.get("/sweeps").json()["sweeps"]] == ["outage"]
