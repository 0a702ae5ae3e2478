"""The whole path over HTTP with real Ray and a real database: submit, run, query."""

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time

import httpx
import numpy as np
import pytest
from scipy import stats as sp

import core
from service.cli import embedded_service

pytestmark = pytest.mark.ray


def serve_in_process(db_url):
    return embedded_service(db_url, lease_seconds=30)


def wait_done(get, sweep_id, timeout=240):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        s = get(f"/sweeps/{sweep_id}").json()
        if s["status"] in ("done", "failed", "cancelled"):
            return s
        time.sleep(0.3)
    raise AssertionError(f"sweep {sweep_id} did not finish: {s}")


SPEC = {"name": "e2e", "env": "cartpole", "algorithm": "double_ac", "steps": 1500, "seeds": 8,
        "grid": {"lambda_theta": [0.75, 0.0]}, "curve_points": 15}


def test_sweep_over_http_equals_scipy_and_local_trials(local_ray, db_url, engine):
    with serve_in_process(db_url) as client:
        created = client.post("/sweeps", json=SPEC).json()
        assert created["n_trials"] == 16
        # the API answers promptly while the sweep runs (the loop is never blocked)
        latencies = []
        while client.get(f"/sweeps/{created['id']}").json()["status"] != "done":
            start = time.perf_counter()
            assert client.get("/health").status_code == 200
            latencies.append(time.perf_counter() - start)
            time.sleep(0.05)
        assert latencies and max(latencies) < 1.0
        sweep_id = created["id"]
        trials = client.get(f"/sweeps/{sweep_id}/trials").json()["trials"]
        results = client.get(f"/sweeps/{sweep_id}/results").json()["configs"]
        table = client.get(f"/sweeps/{sweep_id}/significance").json()["rows"]
        curves = client.get(f"/sweeps/{sweep_id}/curves").json()["curves"]
    assert len(trials) == 16 and all(t["status"] == "done" and t["node_id"] for t in trials)
    by_config = {}
    for t in trials:
        by_config.setdefault(t["config_id"], []).append(t["total_return"])
    for r in results:
        x = np.array(by_config[r["config_id"]])
        assert r["n"] == 8 and r["mean"] == pytest.approx(x.mean(), rel=1e-12)
        assert r["se"] == pytest.approx(sp.sem(x), rel=1e-12)
    (row,) = table
    a, b = np.array(by_config[row["a"]]), np.array(by_config[row["b"]])
    assert row["p_value"] == pytest.approx(sp.ttest_ind(a, b, equal_var=row["equal_var"]).pvalue, rel=1e-12)
    assert row["variance_test"] == ("bartlett" if row["normal_a"] and row["normal_b"] else "levene")
    assert len(curves) == 2 and len(curves[0]["mean"]) == 15
    # a stored trial is core.run_trial with the parameters the API shows (defaults included)
    t = trials[5]
    local = core.run_trial("cartpole", "double_ac", t["params"], 1500, t["seed"], 15)
    assert (local.total_return, local.events) == (t["total_return"], t["events"])


def test_a_trial_that_raises_is_failed_and_the_rest_goes_on(local_ray, tmp_path, monkeypatch):
    db_url = f"sqlite:///{tmp_path / 'f.db'}"
    spec = {**SPEC, "seeds": 3, "steps": 300, "grid": {"lambda_theta": [0.75]}}
    import worker.tasks as tasks

    real = tasks.run_trial_task

    class Boom:  # the task of seed 1 raises inside the trial
        @staticmethod
        def remote(env, algorithm, params, steps, seed, curve_points):
            return (failing if seed == 1 else real).remote(env, algorithm, params, steps, seed, curve_points)

    import ray

    @ray.remote(max_retries=0)
    def failing(*args):
        raise ZeroDivisionError("the trial divided by zero")

    monkeypatch.setattr("worker.dispatcher.run_trial_task", Boom)
    with serve_in_process(db_url) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        s = wait_done(client.get, sid)
        trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    assert s["status"] == "failed" and s["progress"]["done"] == 2 and s["progress"]["failed"] == 1
    (bad,) = [t for t in trials if t["status"] == "failed"]
    assert bad["seed"] == 1 and "ZeroDivisionError: the trial divided by zero" in bad["error"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_service(db_url, port, extra=(), stderr=subprocess.DEVNULL):
    env = {**os.environ, "MLSWEEP_DB": db_url, "MLSWEEP_LEASE_SECONDS": "20"}
    proc = subprocess.Popen([sys.executable, "-m", "service.cli", "serve", "--port", str(port), *extra], env=env,
                            start_new_session=True, stdout=subprocess.DEVNULL, stderr=stderr, text=True)
    url = f"http://127.0.0.1:{port}"
    for _ in range(120):
        try:
            if httpx.get(url + "/health", timeout=1).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            pass
        time.sleep(0.5)
    proc.kill()
    raise AssertionError("the service did not start")


def kill_group(proc):
    os.killpg(proc.pid, signal.SIGKILL)  # the service and the Ray it embedded, as in a crash
    proc.wait()


def test_sigterm_stops_the_service_gracefully(tmp_path):
    """What systemd or `docker stop` sends: uvicorn's graceful shutdown (the dispatcher
    stopped), then uvicorn re-raises the signal, so the process ends by SIGTERM -- not
    through the abrupt exit that ray.init installs for it (a traceback and exit 15)."""
    proc, _ = start_service(f"sqlite:///{tmp_path / 'term.db'}", free_port(), stderr=subprocess.PIPE)
    try:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)  # whatever of the embedded Ray is left
    assert proc.returncode in (0, -signal.SIGTERM), err
    assert "Traceback" not in err and "SIGTERM received" not in err, err


@pytest.mark.slow
def test_sigkill_mid_sweep_then_restart_finishes_every_trial_once(tmp_path):
    db_url = f"sqlite:///{tmp_path / 'crash.db'}"
    spec = {"name": "crash", "env": "mountaincar", "algorithm": "catv", "steps": 150_000, "seeds": 6,
            "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}
    proc, url = start_service(db_url, free_port())
    try:
        sid = httpx.post(url + "/sweeps", json=spec).json()["id"]
        while httpx.get(f"{url}/sweeps/{sid}").json()["progress"]["done"] < 3:
            time.sleep(0.2)
        before = {t["trial_id"]: t for t in httpx.get(f"{url}/sweeps/{sid}/trials").json()["trials"]}
    finally:
        kill_group(proc)
    proc, url = start_service(db_url, free_port())
    try:
        final = wait_done(lambda p: httpx.get(url + p), sid)
        after = httpx.get(f"{url}/sweeps/{sid}/trials").json()["trials"]
    finally:
        kill_group(proc)
    assert final["status"] == "done" and final["progress"]["done"] == 12
    assert len({(t["config_id"], t["seed"]) for t in after}) == 12 == len(after)
    for t in after:  # what was done before the crash was not run again
        if before[t["trial_id"]]["status"] == "done":
            assert t["attempts"] == 1 and t["total_return"] == before[t["trial_id"]]["total_return"]


@pytest.mark.slow
def test_killed_ray_worker_process_is_retried(local_ray, tmp_path):
    db_url = f"sqlite:///{tmp_path / 'kill.db'}"
    spec = {"name": "kill", "env": "mountaincar", "algorithm": "catv", "steps": 400_000, "seeds": 2,
            "grid": {"epsilon": [0.1]}, "curve_points": 10}
    with serve_in_process(db_url) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        victims = []
        deadline = time.monotonic() + 60
        while not victims and time.monotonic() < deadline:
            out = subprocess.run(["pgrep", "-f", "ray::run_trial_task"], capture_output=True, text=True)
            victims = [int(p) for p in out.stdout.split()]
            time.sleep(0.2)
        assert victims, "no Ray worker was running a trial"
        os.kill(victims[0], signal.SIGKILL)
        s = wait_done(client.get, sid)
        trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    assert s["status"] == "done" and all(t["status"] == "done" for t in trials)
    local = core.run_trial("mountaincar", "catv", trials[0]["params"], 400_000, trials[0]["seed"], 10)
    assert local.total_return == trials[0]["total_return"]
