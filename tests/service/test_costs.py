"""The estimate of a sweep's work: what a submit answers and `GET /work` serves is the trials not
done at the cost per step that the database's finished trials measured (priors on an empty
database), each trial counted once however many sweeps hold it."""

import numpy as np
import pytest
from fastapi.testclient import TestClient

from core.costs import PRIOR_SETUP, CostModel, machine_priors
from core.trial import TrialResult
from service.api.app import create_app
from service.settings import Settings
from service.store import queue
from service.store.engine import session_scope

PRIORS = machine_priors().per_step  # this machine's, as the service's estimates use them

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

SPEC = {"name": "w", "env": "mountaincar", "algorithm": "catv", "steps": 1000, "seeds": 3, "curve_points": 2,
        "grid": {"alpha_w": [0.01, 0.1]}}


@pytest.fixture
def client(db_url):
    with TestClient(create_app(Settings(db=db_url))) as c:
        c.sessions = c.app.state.store.writes
        yield c


def finish(client, seconds: float, cpu_seconds: float | None = None) -> int:
    """Every pending trial done, each having taken ``seconds`` (nothing runs), of CPU time
    ``cpu_seconds`` (none: as a trial stored before the CPU time was kept)."""
    with session_scope(client.sessions) as s:
        claimed = queue.claim_pending_trials(session=s, worker="w", limit=1000, lease_seconds=60)
        queue.record_results(session=s, results=[
            (c.trial_id, TrialResult(-1.0, 0, np.zeros(2), c.steps, seconds, cpu_seconds), None) for c in claimed])
    return len(claimed)


def test_on_an_empty_database_the_estimate_is_the_priors(client):
    created = client.post("/sweeps", json=SPEC).json()
    assert (created["n_trials"], created["to_run"]) == (6, 6)
    assert created["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 1000 * PRIORS[
        ("mountaincar", "catv")]))


def test_finished_trials_set_the_rate_and_cost_nothing_again(client):
    first = client.post("/sweeps", json=SPEC).json()
    assert finish(client, seconds=0.5) == 6  # 0.5 ms a step
    again = client.post("/sweeps", json=SPEC).json()
    assert (again["to_run"], again["estimated_seconds"]) == (0, 0)
    longer = client.post("/sweeps", json={**SPEC, "steps": 4000}).json()  # new configurations, same kind
    assert longer["to_run"] == 6
    assert longer["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 4000 * 0.5 / 1000))
    assert client.get("/work", params={"sweeps": f"{first['id']},{longer['id']}"}).json()["to_run"] == 6


def test_the_rate_is_learnt_from_cpu_time_where_a_trial_kept_it(client):
    """A trial that waited for the CPU (wall 0.5 s, CPU 0.125 s) costs its CPU time: on a busy
    machine the wall time would make the estimate of the next sweep four times too long."""
    created = client.post("/sweeps", json=SPEC).json()
    assert finish(client, seconds=0.5, cpu_seconds=0.125) == 6
    longer = client.post("/sweeps", json={**SPEC, "steps": 4000}).json()
    assert longer["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 4000 * 0.125 / 1000))
    trials = client.get(f"/sweeps/{created['id']}/trials").json()["trials"]
    assert {(t["seconds"], t["cpu_seconds"]) for t in trials} == {(0.5, 0.125)}


def test_work_counts_a_trial_shared_by_sweeps_once(client):
    a = client.post("/sweeps", json=SPEC).json()
    b = client.post("/sweeps", json={**SPEC, "grid": {"alpha_w": [0.1, 0.5]}}).json()  # shares alpha_w 0.1
    both = client.get("/work", params={"sweeps": f"{b['id']},{a['id']}"}).json()
    assert both["sweeps"] == sorted([a["id"], b["id"]]) and both["to_run"] == 9
    assert both["estimated_seconds"] == pytest.approx(a["estimated_seconds"] * 9 / 6)


def test_work_of_an_unknown_sweep_or_bad_ids_is_a_clear_error(client):
    a = client.post("/sweeps", json=SPEC).json()
    missing = client.get("/work", params={"sweeps": f"{a['id']},999"})
    assert missing.status_code == 404 and "999" in missing.json()["detail"]
    bad = client.get("/work", params={"sweeps": "1,x"})
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"] == ["query", "sweeps"]


def test_priors_of_kinds_not_yet_measured_scale_as_the_measured_ran(client):
    """On a machine twice as slow as the priors', a mountain car sweep's trials measure twice their
    prior: a cart pole sweep (no trial of it finished) is then estimated at twice its prior too."""
    client.post("/sweeps", json=SPEC)
    assert finish(client, seconds=2 * 1000 * PRIORS[("mountaincar", "catv")]) == 6
    other = client.post("/sweeps", json={**SPEC, "env": "cartpole"}).json()
    assert other["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 2 * 1000 * PRIORS[
        ("cartpole", "catv")]))


def test_a_local_estimate_scales_the_priors_by_this_machines_probe(tmp_path, monkeypatch):
    """`mlsweep reproduce` runs its trials here: on an empty database its estimate is the priors
    times the probe's time here over its time on the priors' machine -- and the probe runs only
    while some kind of trial has no measurement."""
    from service.cli.local import LocalService
    from service.store.engine import Store
    from service.store.migrate import upgrade

    probes = []
    monkeypatch.setattr("service.cli.local.machine_scale", lambda: probes.append(1) or 1.5)
    db = f"sqlite:///{tmp_path / 'probe.db'}"
    upgrade(db)
    store = Store.open(db, pool_size=2)
    try:
        service = LocalService(store, Settings(db=db))
        created = service.submit(SPEC)
        assert created["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 1.5 * 1000 * PRIORS[
            ("mountaincar", "catv")]))
        assert service.work([created["id"]])["estimated_seconds"] == created["estimated_seconds"]
        assert len(probes) == 2
        with session_scope(store.writes) as s:  # every trial of the kind measured: no probe
            claimed = queue.claim_pending_trials(session=s, worker="w", limit=3, lease_seconds=60)
            queue.record_results(session=s, results=[
                (c.trial_id, TrialResult(-1.0, 0, np.zeros(2), c.steps, 0.5, 0.25), None) for c in claimed])
        assert service.work([created["id"]])["estimated_seconds"] == pytest.approx(3 * (PRIOR_SETUP + 0.25))
        assert len(probes) == 2
    finally:
        store.close()


def test_the_probe_is_the_median_cpu_time_of_its_trial_here(monkeypatch):
    """Timings are not asserted (a shared machine): the probe runs its declared trial, a short one
    first to load it, and takes the median CPU time of the timed runs; on a CPU of no kind with
    priors of its own the scale is that over the default priors' probe time."""
    from core import costs

    calls, times = [], iter([9.0, 0.3, 0.1, 0.5, 0.2, 0.4])

    def run_trial(env, algorithm, params, steps, seed, curve_points):  # noqa: ANN001, ANN202 - run_trial's
        calls.append((env, algorithm, params, steps))
        return TrialResult(-1.0, 0, np.zeros(1), steps, 1.0, next(times))

    monkeypatch.setattr("core.trial.run_trial", run_trial)
    assert costs.probe_seconds() == 0.3  # the median of the 5 timed runs, not the first
    env, algorithm, params, steps = costs.PROBE
    assert calls == [(env, algorithm, params, 10)] + [(env, algorithm, params, steps)] * costs.PROBE_REPEATS
    monkeypatch.setattr(costs, "probe_seconds", lambda: 2 * costs.DEFAULT_PRIORS.probe_seconds)
    monkeypatch.setenv("NUMBA_CPU_NAME", "a-cpu-not-measured")
    assert costs.machine_scale.__wrapped__() == pytest.approx(2.0)


def test_a_kind_of_cpu_with_priors_of_its_own_is_not_probed(monkeypatch):
    """Its priors stand at the speed full reproductions ran at there, which a half-second probe
    on a shared machine knows less well than they do: they are taken as they are."""
    from core import costs

    monkeypatch.setattr(costs, "probe_seconds", lambda: pytest.fail("probed"))
    for cpu in costs.PRIORS:
        monkeypatch.setenv("NUMBA_CPU_NAME", cpu)
        assert costs.machine_scale.__wrapped__() == 1.0


def test_the_zen5_priors_stand_at_its_full_reproductions_speed():
    """Measured in the machine's fast moments, then brought to the speed full reproductions ran at:
    every kind by the same factor, the probe's time with them, so that a CPU of no known kind,
    scaled by its probe against the default priors, is estimated as before."""
    from core import costs

    fast, factor = costs.ZEN5_AT_PROBE, costs.ZEN5_RUN_SPEED
    assert costs.ZEN5.per_step == pytest.approx({k: v * factor for k, v in fast.per_step.items()})
    assert costs.ZEN5.probe_seconds == pytest.approx(fast.probe_seconds * factor)
    for k, v in costs.ZEN5.per_step.items():
        assert v / costs.ZEN5.probe_seconds == pytest.approx(fast.per_step[k] / fast.probe_seconds)


def test_the_priors_are_those_of_this_machines_kind_of_cpu(monkeypatch):
    """A kernel's code and speed differ by CPU, and by kind of trial differently: a kind of CPU
    measured has priors of its own, for every kind of trial the others have; any other CPU the
    default ones (scaled by its probe)."""
    from core import costs

    assert all(p.per_step.keys() == costs.DEFAULT_PRIORS.per_step.keys() for p in costs.PRIORS.values())
    assert costs.machine_priors("znver3") is costs.PRIORS["znver3"] is not costs.PRIORS["znver5"]
    assert costs.machine_priors("a-cpu-not-measured") is costs.DEFAULT_PRIORS
    assert costs.machine_priors() is costs.PRIORS.get(costs.host_cpu(), costs.DEFAULT_PRIORS)
    assert CostModel().priors is CostModel.from_observed({}).priors is costs.machine_priors().per_step
    monkeypatch.setenv("NUMBA_CPU_NAME", "generic")  # numba's: what the kernels are compiled for
    assert costs.host_cpu() == "generic"


def test_a_service_whose_trials_run_here_scales_the_priors_by_its_probe(client):
    client.app.state.prior_scale = lambda: None  # not measured yet: the priors as they are
    first = client.post("/sweeps", json=SPEC).json()
    assert first["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 1000 * PRIORS[
        ("mountaincar", "catv")]))
    client.app.state.prior_scale = lambda: 2.0
    again = client.post("/sweeps", json={**SPEC, "steps": 2000}).json()
    assert again["estimated_seconds"] == pytest.approx(6 * (PRIOR_SETUP + 2 * 2000 * PRIORS[
        ("mountaincar", "catv")]))
    work = client.get("/work", params={"sweeps": str(first["id"])}).json()
    assert work["estimated_seconds"] == pytest.approx(2 * first["estimated_seconds"] - 6 * PRIOR_SETUP)


@pytest.mark.parametrize("ray_address", [None, "10.0.0.1:6379"])
def test_serve_probes_this_machine_only_where_its_trials_run_here(monkeypatch, ray_address):
    """`mlsweep serve`'s dispatcher on an embedded Ray runs the trials on this machine: a probe
    measures it first (the dispatcher waits for it, a while at most: Ray's start beside it slows
    it); on a cluster (an address, or RAY_ADDRESS) the machines are others."""
    from types import SimpleNamespace

    from service.cli.main import dispatcher_process_hooks
    from tests.support import wait_until

    events = []

    class Child:
        def __init__(self, env, ray_address):  # noqa: ANN001 - DispatcherProcess's
            pass

        def start(self):  # noqa: ANN202
            events.append("dispatcher")

        def stop(self):  # noqa: ANN202
            events.append("dispatcher stopped")

    class Probe:
        def __init__(self):
            events.append("probe")

        def scale(self) -> float:
            return 1.25

        def wait(self, timeout: float) -> None:
            events.append("probe measured")

        def stop(self) -> None:
            events.append("probe stopped")

    monkeypatch.setattr("worker.child.DispatcherProcess", Child)
    monkeypatch.setattr("worker.probe.MachineProbe", Probe)
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    on_start, on_stop = dispatcher_process_hooks(Settings(db="sqlite://"), ray_address)
    app = SimpleNamespace(state=SimpleNamespace())
    on_start(app)
    wait_until("the dispatcher started", lambda: "dispatcher" in events, timeout=10)
    on_stop(app)
    if ray_address is None:
        assert app.state.prior_scale() == 1.25
        assert events == ["probe", "probe measured", "dispatcher", "probe stopped", "dispatcher stopped"]
    else:
        assert not hasattr(app.state, "prior_scale") and events == ["dispatcher", "dispatcher stopped"]


def test_the_machine_probe_measures_in_a_child():
    from tests.support import wait_until
    from worker.probe import MachineProbe

    probe = MachineProbe()
    try:
        assert probe.scale() is None  # not yet: the child compiles and runs its trials
        wait_until("the probe's child has measured", lambda: probe.proc.poll() is not None, timeout=300)
        assert probe.proc.returncode == 0 and probe.scale() is not None and probe.scale() > 0
    finally:
        probe.stop()
