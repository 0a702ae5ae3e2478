"""A real multi-node Ray cluster on this machine (`ray start --head` plus a second
`ray start --address=...` node), the service started by deploy/start.sh with
--ray-address and PostgreSQL: trials run on both nodes, and when the second node
stops mid-sweep its trials are run again on the head, none lost, none twice."""

import os
import secrets
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
from sqlalchemy import text

from core.costs import machine_priors
from service.store.engine import make_engine
from tests.support import TABLES, free_port, wait_for_line
from worker.dispatcher import Dispatcher

PRIORS = machine_priors().per_step  # this machine's, as the service's estimates use them

pytestmark = [pytest.mark.ray, pytest.mark.postgres, pytest.mark.slow]
ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent


def ray_node(*args):
    """A Ray node in a process group of its own (``--block`` keeps ``ray start`` in the foreground)."""
    return subprocess.Popen([str(BIN / "ray"), "start", "--block", "--num-cpus=1", "--disable-usage-stats", *args],
                            start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


@pytest.fixture
def cluster_token(monkeypatch):
    """Ray's token authentication (its default): every node, driver and client of the
    cluster reads the same RAY_AUTH_TOKEN, as the deploy manifests give it."""
    token = secrets.token_hex(32)
    monkeypatch.setenv("RAY_AUTH_TOKEN", token)
    return token


def stop(proc):
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def alive_nodes(address):
    code = (f"import ray; ray.init(address='{address}', log_to_driver=False);"
            "print(sum(1 for n in ray.nodes() if n['Alive']))")
    try:
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:  # no head answering yet
        return 0
    return int(out.stdout.strip().splitlines()[-1]) if out.returncode == 0 else 0


def test_sweep_on_a_two_node_cluster_survives_losing_a_node(pg_database, cluster_token):
    engine = make_engine(pg_database)
    with engine.begin() as conn:
        conn.execute(text(f"TRUNCATE {TABLES} RESTART IDENTITY CASCADE"))
    engine.dispose()
    port = free_port()
    address = f"127.0.0.1:{port}"
    head = ray_node("--head", f"--port={port}", "--include-dashboard=false")
    second = service = worker = None
    try:
        # generous: Ray's first start in a new virtual environment compiles its bytecode, and
        # a fresh clone's head once took over 4 minutes to answer on this shared machine
        deadline = time.monotonic() + 600
        while alive_nodes(address) < 1:  # the head first: a node started before it is up gives up
            assert head.poll() is None, f"the head node exited ({head.returncode})"
            assert time.monotonic() < deadline, "the head node did not start"
            time.sleep(1)
        deadline = time.monotonic() + 240
        second = ray_node(f"--address={address}")
        while alive_nodes(address) < 2:
            assert time.monotonic() < deadline, "the second node did not join"
            if second.poll() is not None:  # it gave up all the same (a slow head): start it again
                second = ray_node(f"--address={address}")
            time.sleep(1)
        api_port = free_port()
        env = {**os.environ, "MLSWEEP_DB": pg_database, "MLSWEEP_LEASE_SECONDS": "30",
               "MLSWEEP": str(BIN / "mlsweep")}
        start = str(ROOT / "deploy" / "start.sh")
        service = subprocess.Popen([start, "serve", "--port", str(api_port), "--ray-address", address],
                                   env=env, start_new_session=True, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL)
        # and a second dispatcher on the same database and cluster, found through RAY_ADDRESS
        worker = subprocess.Popen([start, "worker"], env={**env, "RAY_ADDRESS": address}, text=True,
                                  start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        wait_for_line(worker, "dispatching")
        url = f"http://127.0.0.1:{api_port}"
        for _ in range(120):
            try:
                if httpx.get(url + "/health", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(0.5)
        # 32 trials, each estimated at 1.2 batches: a trial then goes alone in its task and a dispatcher
        # holds one per task slot, so neither can take the whole sweep before the other claims (at
        # a third of a batch each, one held 16 and once ran all 32 while the other was slow to
        # poll); enough left to run after both nodes have finished some, the second is stopped and
        # 2 s have passed (16 once all ended by then, in a loaded full run)
        steps = int(1.2 * Dispatcher.batch_seconds / PRIORS["mountaincar", "catv"])
        spec = {"name": "cluster", "env": "mountaincar", "algorithm": "catv", "steps": steps, "seeds": 16,
                "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}
        sid = httpx.post(url + "/sweeps", json=spec).json()["id"]

        def trials():
            return httpx.get(f"{url}/sweeps/{sid}/trials", timeout=10).json()["trials"]

        # run until both nodes have finished trials, then stop the second one
        deadline = time.monotonic() + 300
        while len({t["node_id"] for t in trials() if t["status"] == "done"}) < 2:
            assert time.monotonic() < deadline, "trials did not run on both nodes"
            time.sleep(0.2)
        stop(second)
        second = None
        time.sleep(2)  # results the second node sent before it died are recorded by now
        before = trials()
        assert any(t["status"] != "done" for t in before), "the sweep ended before the node was stopped"
        deadline = time.monotonic() + 300
        while httpx.get(f"{url}/sweeps/{sid}").json()["status"] != "done":
            assert time.monotonic() < deadline, "the sweep did not finish after losing a node"
            time.sleep(0.5)
        after = trials()
    finally:
        for p in (service, worker, second, head):
            if p is not None:
                stop(p)
    done_before = {t["trial_id"] for t in before if t["status"] == "done"}
    assert len(after) == 32 and all(t["status"] == "done" for t in after)
    assert len({(t["config_id"], t["seed"]) for t in after}) == 32  # none lost, none twice
    nodes = {t["node_id"] for t in after}
    assert len(nodes) == 2  # trials ran on both nodes
    late = [t for t in after if t["trial_id"] not in done_before]
    assert late and len({t["node_id"] for t in late}) == 1  # after the loss: all on the head
    engine = make_engine(pg_database)
    with engine.connect() as conn:  # both dispatchers took part, and each trial was done once
        dispatchers = conn.execute(text("SELECT count(DISTINCT worker) FROM trial")).scalar()
        done = conn.execute(text("SELECT count(*) FROM trial WHERE status = 'done'")).scalar()
    engine.dispose()
    assert dispatchers == 2 and done == 32
