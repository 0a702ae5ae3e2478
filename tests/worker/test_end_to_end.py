"""The whole path over HTTP with real Ray and a real database: submit, run, query."""

import contextlib
import os
import signal
import subprocess
import sys

import httpx
import numpy as np
import pytest
import ray
from scipy import stats as sp

import core
from tests.support import free_port, kill_group, serve_in_process, start_service, wait_done, wait_until
from tests.worker.traced import attempts, traced_task

pytestmark = pytest.mark.ray


SPEC = {"name": "e2e", "env": "cartpole", "algorithm": "double_ac", "steps": 1500, "seeds": 8,
        "grid": {"lambda_theta": [0.75, 0.0]}, "curve_points": 15}


def test_sweep_over_http_equals_scipy_and_local_trials(local_ray, db_url, engine):
    with serve_in_process(db_url) as client:
        created = client.post("/sweeps", json=SPEC).json()
        assert created["n_trials"] == 16
        sweep_id = created["id"]

        def ended() -> bool:  # and the API answers while the sweep runs (how fast: bench/bench_load.py)
            assert client.get("/health").status_code == 200
            return client.get(f"/sweeps/{sweep_id}").json()["status"] in ("done", "failed", "cancelled")

        wait_until("the sweep ends", ended, every=0.05)
        assert client.get(f"/sweeps/{sweep_id}").json()["status"] == "done"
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
    for c in curves:  # each configuration's curve: the mean of its seeds' run_trial curves, and SciPy's sem
        params = next(t["params"] for t in trials if t["config_id"] == c["config_id"])
        runs = np.array([core.run_trial("cartpole", "double_ac", params, 1500, s, 15).curve for s in range(8)])
        np.testing.assert_allclose(c["mean"], runs.mean(axis=0), rtol=1e-12)
        np.testing.assert_allclose(c["se"], sp.sem(runs, axis=0), rtol=1e-9, atol=1e-15)
        assert c["n"] == 8
    # a stored trial is core.run_trial with the parameters the API shows (defaults included)
    t = trials[5]
    local = core.run_trial("cartpole", "double_ac", t["params"], 1500, t["seed"], 15)
    assert (local.total_return, local.events) == (t["total_return"], t["events"])


def test_a_trial_that_raises_is_failed_and_the_rest_goes_on(local_ray, tmp_path, monkeypatch):
    db_url = f"sqlite:///{tmp_path / 'f.db'}"
    spec = {**SPEC, "seeds": 3, "steps": 300, "grid": {"lambda_theta": [0.75]}}
    import worker.tasks as tasks

    @ray.remote(max_retries=0)
    def batch_with_a_failing_seed(trials):  # the dispatcher's task, whose trial of seed 1 raises
        def run(prepared, claimed, workspace):
            if claimed.seed == 1:
                raise ZeroDivisionError("the trial divided by zero")
            return tasks.run_claimed(prepared, claimed, workspace)

        return {"outcomes": tasks.run_batch(trials, run), "node_id": "test"}

    monkeypatch.setattr("worker.dispatcher.run_trials_task", batch_with_a_failing_seed)
    with serve_in_process(db_url) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        s = wait_done(client.get, sid)
        trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    assert s["status"] == "failed" and s["progress"]["done"] == 2 and s["progress"]["failed"] == 1
    (bad,) = [t for t in trials if t["status"] == "failed"]
    assert bad["seed"] == 1 and "ZeroDivisionError: the trial divided by zero" in bad["error"]
    # the other trials of its batch were stored as they ran
    for t in trials:
        if t["status"] == "done":
            local = core.run_trial("cartpole", "double_ac", t["params"], 300, t["seed"], spec.get("curve_points", 100))
            assert local.total_return == t["total_return"]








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


def test_the_services_dispatcher_starts_once_after_the_machine_probe(tmp_path):
    """On an embedded Ray the dispatcher's child starts after this machine's probe, from a thread
    that lives as long as it does (a child dies with the thread that started it: it was killed
    at once and restarted); a sweep runs, and the stop ends it without a restart."""
    proc, url = start_service(f"sqlite:///{tmp_path / 'once.db'}", free_port(), stderr=subprocess.PIPE)
    try:
        sid = httpx.post(url + "/sweeps", json={"name": "once", "env": "cartpole", "algorithm": "ac", "steps": 200,
                                                "seeds": 4, "curve_points": 2}).json()["id"]
        assert wait_done(lambda p: httpx.get(url + p), sid)["status"] == "done"
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
    assert err.count("dispatching from") == 1 and "the dispatcher process ended" not in err, err


WARM = """
import os, sys, time, ray
from worker.dispatcher import start_ray
start_ray(None, num_cpus=2)

@ray.remote
def seen():  # defined here, pickled by value: running it imports nothing of ours
    return os.getpid(), "worker.tasks" in sys.modules, "numba.np.arraymath" in sys.modules

warm, deadline = set(), time.monotonic() + 120
while len(warm) < 2 and time.monotonic() < deadline:
    warm |= {pid for pid, *ready in ray.get([seen.remote(), seen.remote()]) if ready == [True, True]}
    time.sleep(0.2)
print(len(warm))
"""


def test_an_embedded_rays_workers_are_ready_before_the_first_trial(tmp_path):
    """Each CPU's worker process has imported the trials' module and made numba's first compiled
    call (numba's own NumPy implementations loaded) with no trial run: what a first trial would
    spend about a second on is done while Ray waits for work."""
    out = subprocess.run([sys.executable, "-c", WARM], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[-1] == "2", out.stderr


BROKEN_WARM_UP = """
import logging, time, ray
import worker.dispatcher
logging.basicConfig(level=logging.WARNING)

@ray.remote(max_retries=0)
def broken():
    raise RuntimeError("no compiled code here")

worker.dispatcher.warm_up_task = broken
worker.dispatcher.start_ray(None, num_cpus=2)
time.sleep(5)
"""


def test_a_failed_warm_up_is_said(tmp_path):
    """Nothing waits for a warm-up, so one that fails says so in the log, with its cause."""
    out = subprocess.run([sys.executable, "-c", BROKEN_WARM_UP], cwd=tmp_path, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    said = "a Ray worker's warm-up failed, its first trial will start slower: RuntimeError: no compiled code here"
    assert out.stderr.count(said) == 2, out.stderr


@pytest.mark.slow
def test_sigkill_mid_sweep_then_restart_finishes_every_trial_once(tmp_path):
    db_url = f"sqlite:///{tmp_path / 'crash.db'}"
    spec = {"name": "crash", "env": "mountaincar", "algorithm": "catv", "steps": 150_000, "seeds": 6,
            "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}
    proc, url = start_service(db_url, free_port())
    try:
        sid = httpx.post(url + "/sweeps", json=spec).json()["id"]
        wait_until("three trials done", lambda: httpx.get(f"{url}/sweeps/{sid}").json()["progress"]["done"] >= 3)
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
    in_flight = {i for i, t in before.items() if t["status"] == "running"}
    assert in_flight, "no trial was in flight when the service was killed"
    for t in after:
        if before[t["trial_id"]]["status"] == "done":  # what was done before the crash was not run again
            assert t["attempts"] == 1 and t["total_return"] == before[t["trial_id"]]["total_return"]
    # what was in flight was claimed again (one may have been stored in the instant before the kill)
    assert any(t["attempts"] == 2 for t in after if t["trial_id"] in in_flight)


@pytest.mark.slow
def test_killed_ray_worker_process_is_retried(local_ray, tmp_path, monkeypatch):
    db_url = f"sqlite:///{tmp_path / 'kill.db'}"
    spec = {"name": "kill", "env": "mountaincar", "algorithm": "catv", "steps": 400_000, "seeds": 2,
            "grid": {"epsilon": [0.1]}, "curve_points": 10}
    folder = tmp_path / "attempts"
    folder.mkdir()
    monkeypatch.setattr("worker.dispatcher.run_trials_task", traced_task(folder))

    def running_seed_0():
        return [pid for pid, batch in attempts(folder) if any(seed == 0 for _, seed in batch)]

    with serve_in_process(db_url) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        pid = wait_until("a trial in flight", running_seed_0, timeout=120)[0]
        # it runs still (seed 1 may have finished already on a busy machine)
        assert [t["status"] for t in client.get(f"/sweeps/{sid}/trials").json()["trials"] if t["seed"] == 0] \
            == ["running"]
        os.kill(pid, signal.SIGKILL)  # the worker process that runs seed 0
        s = wait_done(client.get, sid)
        trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    # seed 0 ran again, in another worker process, and was stored once
    assert len(running_seed_0()) == 2
    assert s["status"] == "done" and all(t["status"] == "done" for t in trials)
    (seed0,) = [t for t in trials if t["seed"] == 0]
    local = core.run_trial("mountaincar", "catv", seed0["params"], 400_000, 0, 10)
    assert local.total_return == seed0["total_return"] and seed0["attempts"] == 1
