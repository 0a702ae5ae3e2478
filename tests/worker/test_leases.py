"""A lease renewed past its first expiry keeps a long trial its dispatcher's; a sweep
cancelled while trials run keeps what runs and starts nothing more."""

import time
from datetime import timedelta

import pytest
from sqlalchemy import select

from service.cli.main import embedded_service
from service.store.engine import make_engine, make_sessionmaker, session_scope
from service.store.models import Trial
from tests.support import wait_done, wait_until

pytestmark = [pytest.mark.ray, pytest.mark.slow]


def test_a_lease_is_renewed_past_its_first_expiry(local_ray, tmp_path):
    db = f"sqlite:///{tmp_path / 'lease.db'}"
    spec = {"name": "long", "env": "mountaincar", "algorithm": "catv", "steps": 3_000_000, "seeds": 1,
            "curve_points": 10}
    with embedded_service(db, lease_seconds=3) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        sessions = make_sessionmaker(make_engine(db))

        def renewed_past_the_first():
            with session_scope(sessions) as s:
                t = s.scalars(select(Trial)).one()
                if t.status != "running" or t.lease_expires_at is None:
                    return False
                return t.lease_expires_at > t.started_at + timedelta(seconds=3 + 1)

        wait_until("the lease renewed past its first expiry", renewed_past_the_first, timeout=120)
        assert client.get(f"/sweeps/{sid}").json()["progress"]["running"] == 1  # still running, still ours
        final = wait_done(client.get, sid)
        (trial,) = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    assert final["status"] == "done" and trial["attempts"] == 1  # never taken back and run again


def test_a_cancel_while_trials_run_keeps_them_and_starts_nothing_more(local_ray, tmp_path):
    db = f"sqlite:///{tmp_path / 'cancel.db'}"
    spec = {"name": "cancel me", "env": "mountaincar", "algorithm": "catv", "steps": 400_000, "seeds": 20,
            "curve_points": 10}
    with embedded_service(db, lease_seconds=30) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        wait_until("trials running", lambda: client.get(f"/sweeps/{sid}").json()["progress"]["running"] > 0)
        cancelled = client.post(f"/sweeps/{sid}/cancel").json()
        assert cancelled["status"] == "cancelled" and cancelled["progress"]["cancelled"] > 0
        wait_until("the running trials end",
                   lambda: client.get(f"/sweeps/{sid}").json()["progress"]["running"] == 0, timeout=120)
        time.sleep(2)  # time enough for a trial that should not start to have started
        final = client.get(f"/sweeps/{sid}").json()
        trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    p = final["progress"]
    assert final["status"] == "cancelled" and p["pending"] == 0 and p["running"] == 0
    assert p["done"] + p["cancelled"] == 20 and p["cancelled"] == cancelled["progress"]["cancelled"]
    assert all(t["status"] in ("done", "cancelled") for t in trials)
