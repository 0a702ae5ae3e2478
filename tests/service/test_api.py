"""The HTTP API without a dispatcher: every bad input is a 4xx naming the problem, storing nothing."""

import csv
import io

import pytest
from fastapi.testclient import TestClient

from service.api.app import create_app
from service.client import Client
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
    (spec(env="nowhere"), "env"),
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
    created = r.json()
    assert r.status_code == 201 and created.pop("estimated_seconds") > 0
    assert created == {"id": 1, "n_configs": 2, "n_trials": 6, "to_run": 6}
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
    for path in ("/openapi.json", "/docs"):  # the API's description follows the read rule too
        with TestClient(create_app(Settings(db=db_url, api_token="s3cret", token_for_reads=True))) as c:
            assert c.get(path).status_code == 401
            assert c.get(path, headers={"Authorization": "Bearer s3cret"}).status_code == 200


def body_of(depth: int) -> bytes:
    return b'{"name": "deep", "env": "cartpole", "algorithm": "ac", "steps": 10, "seeds": 1, "params": {"x": ' \
        + b"[" * depth + b"]" * depth + b"}}"


BAD_BODIES = [  # (body, content type, status, what the detail names)
    (b'{"name": "' + b"x" * (1 << 20) + b'"}', "application/json", 413, "limit"),
    (body_of(100_000), "application/json", 422, "nested deeper"),
    (body_of(40), "application/json", 422, "nested deeper"),
    (b'{"name": "\xff\xfe", "env": "cartpole"}', "application/json", 422, "UTF-8"),
    (b'{"name": "a", "env": "cartpole", "algorithm": "ac", "steps": 10, "seeds": 1, '
     b'"params": {"alpha_w": NaN}}', "application/json", 422, "NaN"),
    (b'{"name": "a", "env": "cartpole", "algorithm": "ac", "steps": 10, "seeds": 1, '
     b'"params": {"alpha_w": -Infinity}}', "application/json", 422, "Infinity"),
    (b'{"name": "a", "env": "cartpole", "algorithm": "ac", "steps": 10, "seeds": 1, '
     b'"params": {"alpha_w": 1e999}}', "application/json", 422, "not finite"),
    (b"name: a", "application/x-yaml", 415, "JSON"),
    (b"name=a", "application/x-www-form-urlencoded", 415, "JSON"),
    (b'{"name": "a"}', "", 415, "JSON"),
    (b'{"name": "a"}', "text/plain", 415, "JSON"),
]


@pytest.mark.parametrize(("body", "content_type", "status", "named"), BAD_BODIES)
def test_bad_bodies_are_4xx_naming_the_problem_and_store_nothing(client, body, content_type, status, named):
    r = client.post("/sweeps", content=body, headers={"content-type": content_type} if content_type else {})
    assert r.status_code == status, r.text
    assert named in r.json()["detail"] and r.json()["errors"] == []
    assert client.get("/sweeps").json()["sweeps"] == []


def test_a_body_over_the_limit_is_refused_while_it_streams(client):
    """Without a Content-Length (chunked), the body is counted as it arrives."""
    def chunks():
        for _ in range(20):
            yield b"[" * 65536
    r = client.post("/sweeps", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413 and "limit" in r.json()["detail"]


def test_a_grid_of_a_million_points_is_422_and_stores_nothing(client):
    axis = [0.001 * (i + 1) for i in range(1000)]
    r = client.post("/sweeps", json=spec(grid={"alpha_w": axis, "alpha_r": axis}))
    assert r.status_code == 422 and "1,000,000 configurations" in r.json()["detail"]
    assert r.json()["errors"][0] == {"loc": ["grid"], "msg": r.json()["errors"][0]["msg"], "type": "spec.relation"}
    assert client.get("/sweeps").json()["sweeps"] == []


def test_every_error_has_the_one_body(client):
    for r in (client.get("/sweeps/999"), client.get("/sweeps/abc"), client.delete("/sweeps"),
              client.post("/sweeps", json={"name": "x"}), client.get("/nowhere")):
        assert set(r.json()) == {"detail", "errors"}, r.json()
        assert isinstance(r.json()["detail"], str) and isinstance(r.json()["errors"], list)


def test_405_names_every_method_of_the_path(client):
    r = client.delete("/sweeps")
    assert r.status_code == 405 and r.headers["allow"] == "GET, POST"
    assert client.put("/sweeps/1/cancel").headers["allow"] == "POST"


def test_lists_come_in_pages_that_follow_next(client):
    ids = [client.post("/sweeps", json=spec(name=f"s{i}", seeds=[i])).json()["id"] for i in range(5)]
    first = client.get("/sweeps?limit=2").json()
    assert [s["id"] for s in first["sweeps"]] == ids[:2] and first["next"] == ids[1]
    second = client.get(f"/sweeps?limit=2&after={first['next']}").json()
    assert [s["id"] for s in second["sweeps"]] == ids[2:4] and second["next"] == ids[3]
    last = client.get(f"/sweeps?limit=2&after={second['next']}").json()
    assert [s["id"] for s in last["sweeps"]] == ids[4:] and last["next"] is None
    assert client.get("/sweeps?limit=5").json()["next"] is None  # exactly a page: no empty page after it
    sid = client.post("/sweeps", json=spec(seeds=7)).json()["id"]  # 2 configurations x 7 seeds
    seen, after = [], 0
    while after is not None:
        page = client.get(f"/sweeps/{sid}/trials?limit=3&after={after}").json()
        assert len(page["trials"]) <= 3
        seen += page["trials"]
        after = page["next"]
    assert len(seen) == 14 and len({t["trial_id"] for t in seen}) == 14
    assert [t["trial_id"] for t in seen] == sorted(t["trial_id"] for t in seen)
    assert {(t["config_id"], t["seed"]) for t in seen} == {(c, s) for c in {t["config_id"] for t in seen}
                                                            for s in range(7)}


def test_the_csv_export_has_every_trial_with_its_parameters(client):
    sid = client.post("/sweeps", json=spec(seeds=1200)).json()["id"]  # 2,400 trials: more than a page
    r = client.get(f"/sweeps/{sid}/trials?format=csv")
    rows = list(csv.DictReader(io.StringIO(r.text)))
    trials = Client(http=client).trials(sid)  # the client follows next
    assert len(rows) == len(trials) == 2400
    by_id = {t["trial_id"]: t for t in trials}
    for row in rows[::97]:
        t = by_id[int(row["trial_id"])]
        assert (int(row["config_id"]), int(row["seed"]), row["status"]) == (t["config_id"], t["seed"], "pending")
        assert float(row["lambda_w"]) == t["params"]["lambda_w"] and row["total_return"] == ""
    assert "sweep-" in r.headers["content-disposition"]
