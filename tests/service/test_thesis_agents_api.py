"""The thesis code's agents through the service: listed by GET /envs on the code's two
environments only, submitted and refused as any algorithm is."""

from fastapi.testclient import TestClient

from core.thesis_code import SWITCHES
from service.api.app import create_app
from service.settings import Settings


def test_the_thesis_agents_are_listed_submitted_and_refused_by_name(tmp_path):
    with TestClient(create_app(Settings(db=f"sqlite:///{tmp_path / 't.db'}"))) as client:
        envs = {e["name"]: e for e in client.get("/envs").json()["envs"]}
        for env in ("cartpole", "mountaincar"):
            listed = envs[env]["algorithms"]
            assert set(SWITCHES) <= set(listed)
            names = {p["name"] for p in listed["thesis_catv"]}
            assert set(SWITCHES["thesis_catv"]) <= names and "epsilon" in names
        assert not set(SWITCHES) & set(envs["pendulum"]["algorithms"])
        spec = {"name": "thesis catv", "env": "mountaincar", "algorithm": "thesis_catv", "steps": 100, "seeds": 2,
                "grid": {"stale_unchosen": [True, False]}}
        created = client.post("/sweeps", json=spec)
        assert created.status_code == 201, created.text
        assert created.json()["to_run"] == 4
        wrong = client.post("/sweeps", json={**spec, "env": "pendulum"})
        assert wrong.status_code == 422 and "own environments only" in wrong.text
