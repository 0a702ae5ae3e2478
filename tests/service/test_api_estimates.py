"""The interval estimates over HTTP, on SQLite and PostgreSQL: each answer equals core.stats on
the stored returns (with the seed the service documents), is the same at every call, declares
its fields in the OpenAPI document, and bad requests are 4xx answers that say why."""

import numpy as np
import pytest
from fastapi.testclient import TestClient

from core import stats
from core.trial import TrialResult
from service.api.app import create_app
from service.settings import Settings
from service.store import queue

SPEC = {"name": "estimates", "env": "cartpole", "algorithm": "ac", "steps": 100, "seeds": 30,
        "grid": {"alpha_w": [0.001, 0.01], "alpha_theta": [0.01, 0.1, 1.0]}, "curve_points": 5}
REPS = 500


def made_up_return(params: dict, seed: int, rng: np.random.Generator) -> float:
    """alpha_theta matters (returns grow with it), alpha_w hardly: a sweep with one sensitive parameter."""
    return float(rng.normal(-300 + 100 * np.log10(params["alpha_theta"]) * -1 + 3 * params["alpha_w"], 20.0))


@pytest.fixture
def ran(db_url):
    """The sweep with every trial done (made-up returns), and its returns by configuration."""
    settings = Settings(db=db_url, bootstrap_reps=REPS)
    with TestClient(create_app(settings), raise_server_exceptions=False) as client:
        sweep_id = client.post("/sweeps", json=SPEC).json()["id"]
        store = client.app.state.store
        with store.write() as session:
            claimed = queue.claim_pending_trials(session=session, worker="test", limit=1000, lease_seconds=60)
        rng = np.random.default_rng(1)
        returns: dict[int, list[float]] = {}
        with store.write() as session:
            for t in claimed:
                ret = made_up_return(t.params, t.seed, rng)
                queue.record_result(session=session, trial_id=t.trial_id,
                                    result=TrialResult(ret, 0, np.zeros(5), 100, 0.01))
                returns.setdefault(t.config_id, []).append((t.seed, ret))
        with store.write() as session:
            queue.refresh_sweep_status(session=session, sweep_id=sweep_id)
        by_config = {c: np.array([r for _, r in sorted(v)]) for c, v in returns.items()}
        yield client, sweep_id, by_config


@pytest.mark.parametrize("estimator", ["mean", "iqm"])
@pytest.mark.parametrize("method", ["percentile", "bca"])
def test_results_with_intervals_equal_core_stats(ran, estimator, method):
    client, sweep_id, returns = ran
    body = client.get(f"/sweeps/{sweep_id}/results?ci=0.9&estimator={estimator}&method={method}").json()
    assert body["ci"] == {"level": 0.9, "estimator": estimator, "method": method, "reps": REPS}
    for row in body["configs"]:
        want = stats.bootstrap_interval(returns[row["config_id"]], estimator, 0.9, method, REPS,
                                        seed=(0, row["config_id"]))
        assert row["ci"] == {"estimate": want.estimate, "low": want.low, "high": want.high}
        assert row["ci"]["low"] < row["ci"]["estimate"] < row["ci"]["high"]
    again = client.get(f"/sweeps/{sweep_id}/results?ci=0.9&estimator={estimator}&method={method}").json()
    assert again == body
    plain = client.get(f"/sweeps/{sweep_id}/results").json()
    assert plain["ci"] is None and all(r["ci"] is None for r in plain["configs"])


def test_improvement_equals_core_stats_and_names_unknown_configurations(ran):
    client, sweep_id, returns = ran
    a, b = sorted(returns)[:2]
    body = client.get(f"/sweeps/{sweep_id}/improvement?a={a}&b={b}&ci=0.95").json()
    want = stats.improvement_interval(returns[a], returns[b], 0.95, REPS, seed=(0, a, b))
    assert body == {"a": a, "b": b, "n_a": 30, "n_b": 30, "level": 0.95, "probability": want.estimate,
                    "low": want.low, "high": want.high}
    assert body["probability"] == stats.probability_of_improvement(returns[a], returns[b])
    missing = client.get(f"/sweeps/{sweep_id}/improvement?a={a}&b=999999")
    assert missing.status_code == 404 and "999999" in missing.json()["detail"]
    assert client.get(f"/sweeps/{sweep_id}/improvement?a={a}").status_code == 422
    assert client.get(f"/sweeps/{sweep_id}/improvement?a={a}&b={b}&ci=1").status_code == 422


def test_profiles_share_thresholds_and_equal_core_stats(ran):
    client, sweep_id, returns = ran
    chosen = sorted(returns)[:3]
    body = client.get(f"/sweeps/{sweep_id}/profile?configs={','.join(map(str, chosen))}&points=21").json()
    taus = stats.thresholds([returns[c] for c in chosen], 21)
    assert body["thresholds"] == pytest.approx(taus, rel=1e-15) and len(taus) == 21
    for p in body["profiles"]:
        want = stats.performance_profile(returns[p["config_id"]], body["thresholds"], 0.95, REPS,
                                         seed=(0, p["config_id"]))
        assert (p["fraction"], p["low"], p["high"]) == (want.fraction, want.low, want.high)
    fixed = client.get(f"/sweeps/{sweep_id}/profile?configs={chosen[0]}&points=3&low=-400&high=-200").json()
    assert fixed["thresholds"] == [-400, -300, -200]
    bad = client.get(f"/sweeps/{sweep_id}/profile?configs={chosen[0]}&low=0&high=-1")
    assert bad.status_code == 422 and "above" in bad.json()["detail"]
    assert client.get(f"/sweeps/{sweep_id}/profile").status_code == 422  # configs is required
    assert client.get(f"/sweeps/{sweep_id}/profile?configs=1,x").status_code == 422


def test_sensitivity_says_which_parameter_matters(ran):
    client, sweep_id, returns = ran
    body = client.get(f"/sweeps/{sweep_id}/sensitivity").json()
    by_name = {p["name"]: p for p in body["parameters"]}
    assert set(by_name) == {"alpha_w", "alpha_theta"}  # the swept ones only
    theta, w = by_name["alpha_theta"], by_name["alpha_w"]
    assert [v["value"] for v in theta["values"]] == [0.01, 0.1, 1.0]
    assert theta["spread"]["low"] > 100  # a 200-point effect, known to a few points
    assert w["spread"]["high"] < 40  # no effect beyond the noise of choosing the best of three
    params = {int(r["config_id"]): r["params"] for r in client.get(f"/sweeps/{sweep_id}/results").json()["configs"]}
    for v in theta["values"]:
        having = [c for c, p in params.items() if p["alpha_theta"] == v["value"]]
        assert v["config_id"] == max(having, key=lambda c: returns[c].mean())
        assert v["estimate"] == pytest.approx(returns[v["config_id"]].mean(), rel=1e-15)


def test_significance_rows_carry_bh_and_improvement(ran):
    client, sweep_id, returns = ran
    rows = client.get(f"/sweeps/{sweep_id}/significance").json()["rows"]
    assert [r["p_bh"] for r in rows] == pytest.approx(stats.benjamini_hochberg([r["p_value"] for r in rows]))
    for r in rows:
        assert r["significant_bh"] == (r["p_bh"] < 0.05)
        assert r["p_improvement"] == stats.probability_of_improvement(returns[r["a"]], returns[r["b"]])


def test_compare_gains_the_best_configurations_improvement_and_profiles(ran):
    client, sweep_id, returns = ran
    other = client.post("/sweeps", json={**SPEC, "name": "unrun", "steps": 200}).json()["id"]  # trials of its own
    body = client.get(f"/compare?sweeps={sweep_id},{sweep_id}&ci=0.9").json()
    best = stats.best(returns)
    assert body["best_improvement"]["a"] == body["best_improvement"]["b"] == best
    assert body["best_improvement"]["probability"] == 0.5  # a configuration against itself
    assert [p["config_id"] for p in body["profiles"]["profiles"]] == [best, best]
    assert body["profiles"]["level"] == 0.9
    unrun = client.get(f"/compare?sweeps={sweep_id},{other}").json()
    assert unrun["best_improvement"] is None and unrun["profiles"] is None


def test_large_sweeps_need_configs_for_intervals(db_url):
    with TestClient(create_app(Settings(db=db_url, max_table_configs=4)), raise_server_exceptions=False) as client:
        sweep_id = client.post("/sweeps", json=SPEC).json()["id"]  # 6 configurations
        for path in ("results?ci=0.95", "sensitivity"):
            r = client.get(f"/sweeps/{sweep_id}/{path}")
            assert r.status_code == 422 and "configurations" in r.json()["detail"], path
        assert client.get(f"/sweeps/{sweep_id}/results").status_code == 200


def test_every_new_field_is_declared(ran):
    client, _, _ = ran
    doc = client.get("/openapi.json").json()
    schemas = doc["components"]["schemas"]
    assert {"IntervalOut", "IntervalSettings", "Improvement", "Profile", "Profiles", "Sensitivity",
            "SensitivityParameter", "SensitivityValue"} <= set(schemas)
    assert {"ci"} <= set(schemas["ConfigSummary"]["properties"])
    assert {"p_bh", "significant_bh", "p_improvement"} <= set(schemas["SignificanceRow"]["properties"])
    assert {"best_improvement", "profiles"} <= set(schemas["Comparison"]["properties"])
    for path in ("/sweeps/{sweep_id}/improvement", "/sweeps/{sweep_id}/profile", "/sweeps/{sweep_id}/sensitivity"):
        assert set(doc["paths"][path]["get"]["responses"]) >= {"200", "404", "422"}


def test_the_report_reads_the_same_sensitivity_as_the_service(ran):
    """The report computes from the trials what /sensitivity serves: the same seeds, the same numbers."""
    from service.analysis.report import SweepData, sensitivity_summary

    client, sweep_id, _ = ran
    sweep = client.get(f"/sweeps/{sweep_id}").json()
    trials = client.get(f"/sweeps/{sweep_id}/trials").json()["trials"]
    data = SweepData("estimates", sweep_id, sweep["spec"], client.get(f"/sweeps/{sweep_id}/results").json()["configs"],
                     {"rows": []}, [], trials)
    with pytest.MonkeyPatch.context() as m:
        m.setattr("service.analysis.report.REPS", REPS)
        table = sensitivity_summary(data)
    served = {p["name"]: p["spread"] for p in client.get(f"/sweeps/{sweep_id}/sensitivity").json()["parameters"]}
    for name, spread in served.items():
        row = next(line for line in table.splitlines() if line.startswith(f"| {name} |"))
        assert f"{spread['estimate']:.1f} [{spread['low']:.1f}, {spread['high']:.1f}]" in row
