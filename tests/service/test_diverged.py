"""Diverged runs over HTTP, on SQLite and PostgreSQL: a non-finite total return is stored as none in
both (PostgreSQL could hold a NaN, SQLite cannot), the configuration counts it, and every answer
follows core.stats' rule (no mean, no t-test; ranked below every finite run) — never a NaN in the
JSON, never a 500."""

import json
import math

import numpy as np
import pytest
from fastapi.testclient import TestClient

from core import stats
from core.trial import TrialResult
from service.api.app import create_app
from service.settings import Settings
from service.store import queue

SPEC = {"name": "diverged", "env": "cartpole", "algorithm": "ac", "steps": 100, "seeds": 10,
        "grid": {"alpha_w": [0.001, 0.01, 0.1]}, "curve_points": 4}
REPS = 300


@pytest.fixture
def ran(db_url):
    """Every trial done: alpha_w 0.1 diverged at 3 of its seeds (NaN and infinities), 0.01 at all."""
    with TestClient(create_app(Settings(db=db_url, bootstrap_reps=REPS)), raise_server_exceptions=False) as client:
        sweep_id = client.post("/sweeps", json=SPEC).json()["id"]
        store = client.app.state.store
        with store.write() as session:
            claimed = queue.claim_pending_trials(session=session, worker="test", limit=100, lease_seconds=60)
        rng = np.random.default_rng(3)
        returns: dict[int, list[tuple[int, float]]] = {}
        for t in claimed:
            ret = float(rng.normal(-200 * t.params["alpha_w"], 10))
            if t.params["alpha_w"] == 0.01 or (t.params["alpha_w"] == 0.1 and t.seed < 3):
                ret = [math.nan, math.inf, -math.inf][t.seed % 3]
            curve = np.array([1.0, 2.0, math.nan, math.nan]) if not math.isfinite(ret) else np.ones(4)
            with store.write() as session:
                queue.record_result(session=session, trial_id=t.trial_id, result=TrialResult(ret, 0, curve, 100, 0.01))
            returns.setdefault(t.config_id, []).append((t.seed, ret))
        by_config = {c: np.array([r for _, r in sorted(v)]) for c, v in returns.items()}
        yield client, sweep_id, by_config


def strict(response) -> dict:
    """The body, read as strict JSON (a NaN or an Infinity in it is an error)."""
    assert response.status_code == 200, response.text
    return json.loads(response.text, parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))


def test_a_diverged_run_is_stored_as_none_and_counted(ran):
    client, sweep_id, returns = ran
    trials = strict(client.get(f"/sweeps/{sweep_id}/trials?limit=100"))["trials"]
    assert sum(t["total_return"] is None for t in trials) == 13 and all(t["status"] == "done" for t in trials)
    configs = {c["params"]["alpha_w"]: c for c in strict(client.get(f"/sweeps/{sweep_id}/results?ci=0.9"))["configs"]}
    assert [(configs[a]["n"], configs[a]["diverged"]) for a in (0.001, 0.01, 0.1)] == [(10, 0), (10, 10), (10, 3)]
    for a in (0.01, 0.1):
        assert configs[a]["mean"] is configs[a]["se"] is configs[a]["ci"]["estimate"] is None
    assert configs[0.001]["mean"] == pytest.approx(np.mean(returns[configs[0.001]["config_id"]]))
    curves = strict(client.get(f"/sweeps/{sweep_id}/curves?configs={configs[0.1]['config_id']}"))["curves"]
    assert curves[0]["mean"][2:] == [None, None]


def test_significance_has_no_test_where_a_run_diverged_and_adjusts_over_the_rest(ran):
    client, sweep_id, returns = ran
    rows = strict(client.get(f"/sweeps/{sweep_id}/significance"))["rows"]
    assert len(rows) == 3
    for r in rows:
        x, y = returns[r["a"]], returns[r["b"]]
        assert r["p_improvement"] == stats.probability_of_improvement(x, y)
        if stats.diverged(x) or stats.diverged(y):
            assert (r["test"], r["p_value"], r["p_holm"], r["p_bh"], r["significant_holm"]) == (
                "diverged", None, None, None, False)
    assert sum(r["test"] == "diverged" for r in rows) == 3  # every pair has a side with a diverged run
    top = strict(client.get(f"/sweeps/{sweep_id}/significance?top=3"))["rows"]
    assert top == []  # only one configuration has a mean: the top by mean leave out the diverged


def test_orderings_rank_diverged_runs_lowest_and_never_take_them_for_the_best(ran):
    client, sweep_id, returns = ran
    ids = sorted(returns)
    a, b = ids[0], ids[2]  # alpha_w 0.001 (finite) against 0.1 (three diverged)
    body = strict(client.get(f"/sweeps/{sweep_id}/improvement?a={b}&b={a}&ci=0.95"))
    want = stats.improvement_interval(returns[b], returns[a], 0.95, REPS, seed=(0, b, a))
    assert (body["probability"], body["low"], body["high"]) == (want.estimate, want.low, want.high)
    profile = strict(client.get(f"/sweeps/{sweep_id}/profile?configs={a},{b}&points=11"))
    assert all(math.isfinite(t) for t in profile["thresholds"])
    assert profile["profiles"][1]["fraction"][0] <= 0.7  # the three diverged runs are above no threshold
    sens = strict(client.get(f"/sweeps/{sweep_id}/sensitivity"))["parameters"][0]
    assert sens["name"] == "alpha_w" and [v["config_id"] for v in sens["values"]] == [a, None, None]
    compared = strict(client.get(f"/compare?sweeps={sweep_id},{sweep_id}"))
    assert (compared["best"]["a"], compared["best"]["b"]) == (a, a)
