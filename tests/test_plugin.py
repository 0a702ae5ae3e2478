"""An environment is a plug-in: one defined only in tests/plugins/corridor.py runs through
core.run_trial (the same as the plain reference), is listed by GET /envs with its parameters,
is validated like the others, and runs as a sweep through a real `mlsweep serve` whose
processes learn of it from MLSWEEP_ENVIRONMENTS -- and no file outside tests/ names it."""

import os
import subprocess
import sys
from pathlib import Path

import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient

import core
from core.errors import ParameterError
from service.api.app import create_app
from service.settings import Settings
from tests.support import free_port, kill_group, start_service, wait_done

ROOT = Path(__file__).resolve().parents[1]
MODULE = "tests.plugins.corridor"


@pytest.fixture(scope="module", autouse=True)
def corridor():
    import tests.plugins.corridor  # noqa: F401  # registers it


@pytest.fixture
def client(tmp_path):
    with TestClient(create_app(Settings(db=f"sqlite:///{tmp_path / 'envs.db'}"))) as c:
        yield c


def test_no_file_outside_the_tests_names_it():
    tracked = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    naming = [f for f in tracked.split() if not f.startswith("tests/") and (ROOT / f).is_file()
              and "corridor" in (ROOT / f).read_bytes().decode("utf-8", "replace")]
    assert naming == []


@pytest.mark.parametrize("algorithm", ["ac", "catv", "double_ac"])
def test_it_runs_through_run_trial_as_the_reference_does(algorithm):
    from tests.reference.agents import reference_trial

    params = {"speed": 0.3, "tolerance": 0.1}  # arrivals often
    fast = core.run_trial("corridor", algorithm, params, 2000, 3, 10)
    total, events, curve, _ = reference_trial("corridor", algorithm, params, 2000, 3, 10)
    assert (fast.total_return, fast.events) == (total, events) and events > 0
    np.testing.assert_allclose(fast.curve, curve, rtol=1e-12)


def test_its_parameters_are_checked_like_any_other():
    with pytest.raises(ParameterError, match="speed"):
        core.run_trial("corridor", "ac", {"speed": -1.0}, 10, 0, 1)
    with pytest.raises(ParameterError, match="does not apply"):
        core.run_trial("corridor", "ac", {"force_mag": 2.0}, 10, 0, 1)
    assert core.run_trial("corridor", "catv", {"tiles_x": 3, "target": -0.5}, 100, 0, 1).steps == 100


def test_get_envs_lists_it_with_its_parameters(client):
    envs = {e["name"]: e for e in client.get("/envs").json()["envs"]}
    assert {"cartpole", "mountaincar", "pendulum", "acrobot", "corridor"} <= set(envs)
    corridor = envs["corridor"]
    assert corridor["events"] == "arrivals" and corridor["variables"] == [{"name": "x", "low": -1.0, "high": 1.0,
                                                                           "tiles": 8}]
    params = {p["name"]: p for p in corridor["algorithms"]["catv"]}
    assert params["speed"] == {"name": "speed", "type": "number", "default": 0.1, "meaning": "the move of the action 1",
                               "minimum": 0.0, "maximum": None, "exclusive_minimum": True,
                               "exclusive_maximum": False, "choices": None}
    assert params["type_target"]["choices"] == ["greedy", "chosen"] and params["offsets"]["default"] == 4
    assert "force_mag" not in params and "epsilon" not in {p["name"] for p in corridor["algorithms"]["ac"]}
    refused = client.post("/sweeps", json={"name": "x", "env": "corridor", "algorithm": "ac", "steps": 200,
                                           "seeds": 1, "params": {"speed": 0}})
    assert refused.status_code == 422 and "speed" in refused.text


@pytest.mark.slow
def test_a_process_that_cannot_import_it_still_loads_the_cached_kernels(tmp_path):
    """Registered by an import of its own (as here, or by a user's script), its kernel is compiled
    in that process and not cached: numba keeps every specialisation of run_agent in one index, and
    ``mlsweep serve`` after ``./dev test`` -- a process that cannot import tests/ -- could not read
    it at all (seen: ModuleNotFoundError: No module named 'tests')."""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    env.pop("PYTHONPATH", None)
    subprocess.run([sys.executable, "-c", "import tests.plugins.corridor, core; "
                    "core.run_trial('corridor', 'ac', {}, 50, 0, 1); core.run_trial('cartpole', 'ac', {}, 50, 0, 1)"],
                   cwd=ROOT, env=env, check=True)
    run_there = ("import importlib.util, core; "
                 "print(importlib.util.find_spec('tests'), core.run_trial('cartpole', 'ac', {}, 50, 0, 1).steps)")
    elsewhere = subprocess.run([sys.executable, "-c", run_there], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert elsewhere.returncode == 0, elsewhere.stderr[-2000:]
    assert elsewhere.stdout.split() == ["None", "50"]  # it could not import tests/, and ran


@pytest.mark.ray
def test_it_runs_as_a_sweep_through_the_service(tmp_path):
    env = {"MLSWEEP_ENVIRONMENTS": MODULE, "PYTHONPATH": str(ROOT)}
    proc, url = start_service(f"sqlite:///{tmp_path / 'plugin.db'}", free_port(), env=env)
    try:
        with httpx.Client(base_url=url, timeout=30) as http:
            assert "corridor" in {e["name"] for e in http.get("/envs").json()["envs"]}
            created = http.post("/sweeps", json={"name": "corridor", "env": "corridor", "algorithm": "catv",
                                                 "steps": 1500, "seeds": 3, "grid": {"epsilon": [0.0, 0.2]},
                                                 "curve_points": 5})
            assert created.status_code == 201, created.text
            sweep = wait_done(http.get, created.json()["id"])
            assert sweep["status"] == "done"
            trials = http.get(f"/sweeps/{sweep['id']}/trials").json()["trials"]
        for t in trials:
            local = core.run_trial("corridor", "catv", t["params"], 1500, t["seed"], 5)
            assert (t["total_return"], t["events"]) == (local.total_return, local.events)
    finally:
        kill_group(proc)


