"""The HTTP API without a dispatcher: every bad input is a 4xx naming the problem, storing nothing."""

import pytest
from fastapi.testclient import TestClient

from service.api.app import create_app
from service.settings import Settings

GOOD = {"name": "ok", "env": "cartpole", "algorithm": "double_ac", "steps": 1000, "seeds": 3,
        "params": {"alpha_theta": 0.001}, "grid": {"lambda_w": [0.9375, 0.75]}, "curve_points": 10}


@pytest.fixture
def client(db_url):
    with TestClient(create_app(Settings(db=db_url, max_trials=10_000)), raise_server_exceptions=False) as c:
        yield c


def spec(**changes):
    out = {**GOOD, **changes}
    return {k: v for k, v in out.items() if v is not ...}


BAD_SPECS = [
    (spec(env="pendulum"), "env"),
    (spec(algorithm="sarsa"), "algorithm"),
    (spec(params={"alpha_thta": 0.1}), "alpha_thta"),
    (spec(params={"epsilon": 0.1}), "epsilon"),  # catv's parameter on double_ac
    (spec(params={"alpha_theta": -1}), "alpha_theta"),
    (spec(params={"alpha_theta": 0}), "alpha_theta"),
    (spec(grid={"lambda_w": [0.5, 1.0]}), "lambda_w"),
    (spec(grid={"lambda_theta": [-0.1]}), "lambda_theta"),
    (spec(algorithm="catv", params={"epsilon": 2}), "epsilon"),
    (spec(params={"alpha_theta": "fast"}), "alpha_theta"),
    (spec(params={"truncated": "yes"}), "truncated"),
    (spec(params={"n_types": 1.5}), "n_types"),
    (spec(steps="many"), "steps"),
    (spec(steps=0), "steps"),
    (spec(steps=1.5), "steps"),
    (spec(seeds=0), "seeds"),
    (spec(seeds=[1, 1]), "seeds"),
    (spec(seeds=[-1]), "seeds"),
    (spec(grid={"lambda_w": []}), "grid"),
    (spec(grid={"alpha_r": [0.01 * (i + 1) for i in range(60)],
                "alpha_w": [0.01 * (i + 1) for i in range(60)]}), "grid"),  # huge: 10,800 > the limit
    (spec(params={"alpha_r": 0.1}, grid={"alpha_r": [0.1, 0.2]}), "alpha_r"),
    (spec(name=""), "name"),
    (spec(name=...), "name"),
    (spec(env=...), "env"),
    (spec(color="red"), "color"),
    (spec(curve_points=5000), "curve_points"),
    (spec(grid={"lambda_w": "0.5"}), "grid"),
    (spec(params=[1, 2]), "params"),
    (spec(params={"offsets": 64, "tiles_theta": 100}), "offsets"),  # too many weights
]


@pytest.mark.parametrize(("body", "name"), BAD_SPECS)
def test_bad_spec_is_422_naming_the_field_and_stores_nothing(client, body, name):
    r = client.post("/sweeps", json=body)
    assert r.status_code == 422, r.text
    assert name in r.json()["detail"]
    assert client.get("/sweeps").json()["sweeps"] == []


@pytest.mark.parametrize("body", [b"{bad json", b"", b"[1, 2]", b"null", b'"a string"'])
def test_malformed_bodies_are_422(client, body):
    r = client.post("/sweeps", content=body, headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["detail"]
    assert client.get("/sweeps").json()["sweeps"] == []


@pytest.mark.parametrize("path", ["/sweeps/999", "/sweeps/999/trials", "/sweeps/999/results",
                                  "/sweeps/999/significance", "/sweeps/999/curves", "/compare?sweeps=1,999"])
def test_unknown_ids_are_404(client, path):
    client.post("/sweeps", json=GOOD)
    r = client.get(path)
    assert r.status_code == 404 and "999" in r.json()["detail"]


@pytest.mark.parametrize(("method", "path", "status"), [
    ("post", "/sweeps/999/cancel", 404), ("get", "/sweeps/abc", 422), ("get", "/sweeps/0", 422),
    ("get", "/sweeps/1/significance?alpha=2", 422), ("get", "/sweeps/1/trials?format=xml", 422),
    ("get", "/compare?sweeps=1", 422), ("get", "/nowhere", 404), ("delete", "/sweeps/1", 405),
])
def test_other_bad_requests(client, method, path, status):
    client.post("/sweeps", json=GOOD)
    r = getattr(client, method)(path)
    assert r.status_code == status and r.json()["detail"]


def test_submit_shows_and_cancels(client):
    r = client.post("/sweeps", json=GOOD)
    assert r.status_code == 201 and r.json() == {"id": 1, "n_configs": 2, "n_trials": 6}
    s = client.get("/sweeps/1").json()
    assert s["status"] == "pending" and s["progress"]["pending"] == 6 and s["spec"]["name"] == "ok"
    trials = client.get("/sweeps/1/trials").json()["trials"]
    assert len(trials) == 6 and trials[0]["params"]["alpha_theta_hat"] == 0.01  # resolved defaults
    csv = client.get("/sweeps/1/trials?format=csv")
    assert csv.headers["content-type"].startswith("text/csv") and len(csv.text.splitlines()) == 7
    assert client.post("/sweeps/1/cancel").json()["status"] == "cancelled"
    assert client.get("/sweeps/1").json()["progress"]["cancelled"] == 6
    assert client.get("/health").json()["status"] == "ok"
    assert client.get("/openapi.json").status_code == 200


def test_api_token_guards_writes(db_url):
    settings = Settings(db=db_url, api_token="s3cret")
    with TestClient(create_app(settings)) as c:
        for headers in ({}, {"Authorization": "Bearer wrong"}, {"Authorization": "s3cret"}):
            r = c.post("/sweeps", json=GOOD, headers=headers)
            assert r.status_code == 401 and "token" in r.json()["detail"]
        assert c.get("/sweeps").json()["sweeps"] == []  # nothing stored; reads stay open
        ok = {"Authorization": "Bearer s3cret"}
        assert c.post("/sweeps", json=GOOD, headers=ok).status_code == 201
        assert c.post("/sweeps/1/cancel").status_code == 401
        assert c.post("/sweeps/1/cancel", headers=ok).status_code == 200
    with TestClient(create_app(Settings(db=db_url, api_token="s3cret", token_for_reads=True))) as c:
        assert c.get("/sweeps").status_code == 401
        assert c.get("/sweeps", headers={"Authorization": "Bearer s3cret"}).status_code == 200
        assert c.get("/health").status_code == 200  # liveness stays open
