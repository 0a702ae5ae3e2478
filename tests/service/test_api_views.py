"""What the dashboard reads beside the thesis' tables, on SQLite and PostgreSQL: when a sweep
was submitted and ended, a sweep's failed trials alone, the significance table and the curves
of chosen configurations (a large sweep's whole answer is too big), Holm-adjusted p-values,
and which requests need the token."""

from datetime import UTC, datetime

import numpy as np
import pytest
from fastapi.testclient import TestClient

from core import stats
from core.trial import TrialResult
from service.api.app import create_app
from service.settings import Settings
from service.store import queue

SPEC = {"name": "views", "env": "cartpole", "algorithm": "ac", "steps": 100, "seeds": 4,
        "grid": {"alpha_w": [0.001, 0.01, 0.1]}, "curve_points": 5}


@pytest.fixture
def ran(db_url):
    """A sweep of 3 configurations x 4 seeds whose trials all ended: made-up returns, one failure."""
    with TestClient(create_app(Settings(db=db_url)), raise_server_exceptions=False) as client:
        sweep_id = client.post("/sweeps", json=SPEC).json()["id"]
        store = client.app.state.store
        with store.write() as session:
            claimed = queue.claim_pending_trials(session=session, worker="test", limit=100, lease_seconds=60)
        rng = np.random.default_rng(3)
        with store.write() as session:
            for i, t in enumerate(claimed):
                if i == 5:
                    queue.record_failure(session=session, trial_id=t.trial_id, error="Boom: <b>bold</b>")
                    continue
                ret = float(rng.normal(10 * t.config_id, 1.0))
                queue.record_result(session=session, trial_id=t.trial_id, result=TrialResult(
                    ret, i, np.linspace(0, ret, 5), 100, 0.01))
        with store.write() as session:
            queue.refresh_sweep_status(session=session, sweep_id=sweep_id)
        yield client, sweep_id


def test_a_sweep_says_when_it_was_submitted_and_when_it_ended(ran):
    client, sweep_id = ran
    sweep = client.get(f"/sweeps/{sweep_id}").json()
    created = datetime.fromisoformat(sweep["created_at"])
    finished = datetime.fromisoformat(sweep["finished_at"])
    assert created.tzinfo is not None and finished.tzinfo is not None
    assert created <= finished <= datetime.now(UTC)
    assert client.get("/sweeps").json()["sweeps"][0]["created_at"] == sweep["created_at"]


def test_a_pending_sweep_has_not_finished(client_without_runs):
    sweep_id = client_without_runs.post("/sweeps", json=SPEC).json()["id"]
    assert client_without_runs.get(f"/sweeps/{sweep_id}").json()["finished_at"] is None


@pytest.fixture
def client_without_runs(db_url):
    with TestClient(create_app(Settings(db=db_url)), raise_server_exceptions=False) as client:
        yield client


def test_trials_by_status(ran):
    client, sweep_id = ran
    failed = client.get(f"/sweeps/{sweep_id}/trials?status=failed").json()["trials"]
    assert [t["error"] for t in failed] == ["Boom: <b>bold</b>"]
    done = client.get(f"/sweeps/{sweep_id}/trials?status=done&limit=5")
    assert len(done.json()["trials"]) == 5 and done.json()["next"] is not None
    assert {t["status"] for t in done.json()["trials"]} == {"done"}
    r = client.get(f"/sweeps/{sweep_id}/trials?status=finished")
    assert r.status_code == 422 and "status" in str(r.json()["errors"])


def test_significance_of_chosen_configurations_and_holm(ran):
    client, sweep_id = ran
    full = client.get(f"/sweeps/{sweep_id}/significance").json()["rows"]
    assert len(full) == 3
    # Holm over the whole table, as core.stats.holm
    assert [r["p_holm"] for r in full] == stats.holm([r["p_value"] for r in full])
    assert all(r["significant_holm"] == (r["p_holm"] < 0.05) for r in full)
    ids = sorted({r["a"] for r in full} | {r["b"] for r in full})
    two = client.get(f"/sweeps/{sweep_id}/significance?configs={ids[2]},{ids[0]}").json()["rows"]
    assert [(r["a"], r["b"]) for r in two] == [(ids[0], ids[2])]
    same = next(r for r in full if (r["a"], r["b"]) == (ids[0], ids[2]))
    assert two[0]["p_value"] == same["p_value"] and two[0]["p_holm"] == two[0]["p_value"]  # a family of one
    r = client.get(f"/sweeps/{sweep_id}/significance?configs={ids[0]},999999")
    assert r.status_code == 404 and "999999" in r.json()["detail"]
    assert client.get(f"/sweeps/{sweep_id}/significance?configs=1;2").status_code == 422


def test_a_large_sweep_asks_for_the_top_k_or_chosen_configurations(ran, db_url):
    client, sweep_id = ran
    means = {c["config_id"]: c["mean"] for c in client.get(f"/sweeps/{sweep_id}/results").json()["configs"]}
    best_two = sorted(means, key=lambda c: -means[c])[:2]
    rows = client.get(f"/sweeps/{sweep_id}/significance?top=2").json()["rows"]
    assert [(r["a"], r["b"]) for r in rows] == [tuple(best_two)]  # best first
    assert client.get(f"/sweeps/{sweep_id}/significance?top=1").status_code == 422
    with TestClient(create_app(Settings(db=db_url, max_table_configs=2))) as small:
        r = small.get(f"/sweeps/{sweep_id}/significance")
        assert r.status_code == 422 and "3 configurations, 3 pairs" in r.json()["detail"]
        assert r.json()["errors"][0]["loc"] == ["query", "top"]
        assert len(small.get(f"/sweeps/{sweep_id}/significance?top=2").json()["rows"]) == 1
        chosen = f"{best_two[0]},{best_two[1]}"
        assert len(small.get(f"/sweeps/{sweep_id}/significance?configs={chosen}").json()["rows"]) == 1


def test_curves_of_chosen_configurations(ran):
    client, sweep_id = ran
    every = client.get(f"/sweeps/{sweep_id}/curves").json()["curves"]
    one = client.get(f"/sweeps/{sweep_id}/curves?configs={every[1]['config_id']}").json()["curves"]
    assert one == [every[1]]
    r = client.get(f"/sweeps/{sweep_id}/curves?configs=999999")
    assert r.status_code == 404 and "999999" in r.json()["detail"]


def test_health_says_which_requests_need_the_token(db_url):
    for settings, writes, reads in ((Settings(db=db_url), False, False),
                                    (Settings(db=db_url, api_token="t"), True, False),
                                    (Settings(db=db_url, api_token="t", token_for_reads=True), True, True)):
        with TestClient(create_app(settings)) as client:
            body = client.get("/health").json()
            assert (body["token_for_writes"], body["token_for_reads"]) == (writes, reads)


def test_the_dashboard_is_served_with_its_files_and_nothing_else(client_without_runs):
    page = client_without_runs.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "script-src 'self'" in page.headers["content-security-policy"]
    for path in ("/dashboard/app.js", "/dashboard/vendor/plotly-cartesian-4.1.1.min.js",
                 "/dashboard/vendor/LICENSE.plotly.js.txt"):
        assert client_without_runs.get(path).status_code == 200, path
    for path in ("/dashboard/../settings.py", "/dashboard/%2e%2e/__init__.py", "/dashboard/nothing.js",
                 "/dashboard/__init__.py"):
        r = client_without_runs.get(path)
        assert r.status_code == 404 and r.json()["detail"], path
