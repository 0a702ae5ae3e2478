"""Small trials go to Ray in batches of about the same estimated work, and batching keeps
recording exactly-once: a worker process killed in the middle of a batch loses no trial of
it and stores none twice."""

import contextlib
import gc
import os
import signal
import threading
import time

import pytest

import core
from core.costs import PRIOR_SETUP, CostModel, machine_priors
from service.store.claims import ClaimedTrial
from tests.support import serve_in_process, wait_done, wait_until
from tests.worker.traced import attempts, traced_task
from worker.dispatcher import Dispatcher

PRIORS = machine_priors().per_step  # this machine's, as the service's estimates use them


def claimed(n: int, steps: int, first: int = 1) -> list[ClaimedTrial]:
    return [ClaimedTrial(first + i, 1, i, "mountaincar", "ac", {}, steps, 10) for i in range(n)]


def packed(monkeypatch, trials: list[ClaimedTrial], capacity: int, **options) -> list[list[int]]:
    """The batches the dispatcher sends for ``trials`` with ``capacity`` free task slots."""
    sent = []

    class Recorder:
        @staticmethod
        def remote(batch):
            sent.append([c.trial_id for c in batch])
            return object()

    monkeypatch.setattr("worker.dispatcher.run_trials_task", Recorder)
    d = Dispatcher(sessions=None, **options)  # type: ignore[arg-type] - packing needs no database
    d._claimed.extend(trials)
    d._submit(capacity)
    return sent


def test_tiny_trials_share_tasks_of_about_the_batch_work(monkeypatch):
    per_trial = PRIOR_SETUP + 100 * PRIORS[("mountaincar", "ac")]
    batches = packed(monkeypatch, claimed(3000, 100), capacity=4, batch_seconds=0.5)
    assert len(batches) == 4
    assert all(len(b) == int(0.5 / per_trial) or len(b) == int(0.5 / per_trial) + 1 for b in batches), \
        [len(b) for b in batches]
    flat = [t for b in batches for t in b]
    assert flat == list(range(1, len(flat) + 1))  # in order, none twice


def test_a_long_trial_goes_alone_and_little_work_is_spread_over_every_free_slot(monkeypatch):
    long = claimed(3, 1_000_000)  # 2 s each, over the batch's 0.5 s
    assert packed(monkeypatch, long, capacity=4) == [[1], [2], [3]]
    few = claimed(8, 1000)  # 24 ms of work: 2 trials to each free slot, not 8 in one task, and the
    # last slot's share halved (at most a CPU's: of 2 CPUs, with 2 slots each)
    assert packed(monkeypatch, few, capacity=4) == [[1, 2], [3, 4], [5, 6], [7]]
    assert packed(monkeypatch, claimed(10, 100), capacity=4, max_batch=2) == [[1, 2], [3, 4], [5, 6], [7, 8]]


def test_tasks_shrink_by_halves_as_the_claimed_work_runs_out(monkeypatch):
    """A sweep's end: one slot frees at a time, and each gets half of what is left, so that the last
    tasks are single trials and the CPUs finish together."""
    sent = []

    class Recorder:
        @staticmethod
        def remote(batch):
            sent.append(len(batch))
            return len(sent)  # a distinct stand-in for each task's reference

    monkeypatch.setattr("worker.dispatcher.run_trials_task", Recorder)
    d = Dispatcher(sessions=None, batch_seconds=0.25)  # type: ignore[arg-type] - packing needs no database
    d._claimed.extend(claimed(64, 1000))  # 3.4 ms each: 218 ms, less than a task's 250
    d._submit(4)
    assert sent == [16, 16, 16, 8]  # each a free slot's share (64/4, 48/3, 32/2) or a CPU's (16/2)
    while d._claimed:  # one slot frees at a time
        d._in_flight.popitem()
        d._submit(4)
    assert sent[4:] == [4, 2, 1, 1] and sum(sent) == 64


def test_the_cost_of_a_kind_of_trial_is_learnt_from_those_that_finish():
    costs = CostModel()
    prior = costs.estimate("pendulum", "catv", 1000)
    assert prior == pytest.approx(PRIOR_SETUP + 1000 * PRIORS[("pendulum", "catv")])
    costs.observe("pendulum", "catv", 1000, kernel_seconds=0.05, setup_seconds=0.01)
    assert costs.per_step[("pendulum", "catv")] == pytest.approx(5e-5)  # the first is taken as it is
    for _ in range(40):
        costs.observe("pendulum", "catv", 1000, kernel_seconds=0.01, setup_seconds=0.001)
    assert costs.estimate("pendulum", "catv", 1000) == pytest.approx(0.011, rel=0.01)
    assert costs.estimate("cartpole", "ac", 10) == pytest.approx(costs.setup + 10 * PRIORS[("cartpole", "ac")])


@pytest.mark.ray
@pytest.mark.slow
def test_a_worker_killed_mid_batch_loses_nothing_and_stores_nothing_twice(local_ray, tmp_path, monkeypatch):
    db_url = f"sqlite:///{tmp_path / 'batch.db'}"
    # 400 trials of about 10 ms: tens to a task, of about half a second each
    spec = {"name": "batch", "env": "mountaincar", "algorithm": "ac", "steps": 5_000, "seeds": 100,
            "grid": {"alpha_w": [0.01, 0.03, 0.1, 0.3]}, "curve_points": 10}
    folder = tmp_path / "attempts"
    folder.mkdir()
    monkeypatch.setattr("worker.dispatcher.run_trials_task", traced_task(folder))
    with serve_in_process(db_url) as client:
        sid = client.post("/sweeps", json=spec).json()["id"]
        # a batch of a tenth of a second or more (ten trials), killed the moment it starts: a
        # batch of two, or a look at the API first, could end before the kill lands
        pid, batch = wait_until("a batch of ten trials or more in flight",
                                lambda: [a for a in attempts(folder) if len(a[1]) >= 10], timeout=120, every=0.01)[0]
        os.kill(pid, signal.SIGKILL)
        victims = [trial_id for trial_id, _ in batch]
        s = wait_done(client.get, sid)
        trials = client.get(f"/sweeps/{sid}/trials").json()["trials"]
    # it was killed mid-batch: the batch ran again in another worker process
    assert sum(batch == trials_of for _, trials_of in attempts(folder)) == 2
    assert s["status"] == "done" and s["progress"]["done"] == 400 == len(trials)
    assert len({(t["config_id"], t["seed"]) for t in trials}) == 400
    for t in trials:  # claimed once each (Ray's retry is not a new claim), and each the trial it is
        assert t["attempts"] == 1
        if t["trial_id"] in victims:
            local = core.run_trial("mountaincar", "ac", t["params"], 5_000, t["seed"], 10)
            assert (local.total_return, local.events) == (t["total_return"], t["events"])


def test_a_drained_queue_is_asked_again_after_a_poll_or_a_nudge(monkeypatch):
    """A claim that finds fewer pending trials than it asked for drained the queue: the
    dispatcher does not ask again at every finished task (a query each, for nothing), but a
    poll later, or at once when a submit nudges it."""
    monkeypatch.setattr("worker.dispatcher.queue.claim_pending_trials", lambda **_: claimed(1, 100))
    monkeypatch.setattr("worker.dispatcher.session_scope", lambda _: contextlib.nullcontext(None))
    d = Dispatcher(sessions=None, poll_seconds=0.5)  # type: ignore[arg-type] - the queue is faked
    assert d._claim_due(time.monotonic())
    d._claim(1)  # as many as asked for: maybe more are pending
    assert d._claim_due(time.monotonic())
    d._claim(10)  # fewer
    assert not d._claim_due(time.monotonic())
    assert d._claim_due(time.monotonic() + 0.5)
    d.nudge()
    assert d._claim_due(time.monotonic())
    assert not d._claim_due(time.monotonic())  # the nudge is taken once


def test_a_submit_wakes_an_idle_dispatcher_in_the_same_process(local_ray, tmp_path):
    """An idle dispatcher polls the database every ``poll_seconds``; a submit through a service in
    its process nudges it, so that a sweep does not wait for the poll (here a minute: it would
    miss the deadline without the nudge)."""
    from service.cli.local import LocalService
    from service.settings import Settings
    from service.store.engine import Store
    from service.store.migrate import upgrade
    from worker.dispatcher import DispatcherThread

    db = f"sqlite:///{tmp_path / 'nudge.db'}"
    upgrade(db)
    store = Store.open(db, pool_size=2)
    idle = threading.Event()

    class Nudge(threading.Event):
        def wait(self, timeout=None):  # noqa: ANN001, ANN202 - threading.Event's
            idle.set()
            return super().wait(timeout)

    thread = DispatcherThread(Dispatcher(store.writes, poll_seconds=60.0, exclusive=True, _nudged=Nudge()))
    thread.start()
    try:
        wait_until("the dispatcher idles (nothing to claim)", idle.is_set, timeout=30)
        service = LocalService(store, Settings(db=db), after_submit=thread.dispatcher.nudge)
        sweep_id = service.submit({"name": "nudged", "env": "mountaincar", "algorithm": "ac", "steps": 100,
                                   "seeds": 2})["id"]
        wait_until("the nudged sweep is done", lambda: service.sweep(sweep_id)["status"] == "done", timeout=30)
    finally:
        thread.join(timeout=10)
        store.close()
    assert not thread.thread.is_alive()  # join's nudge ended the minute-long idle wait at once


def test_a_dispatcher_leaves_its_processs_start_up_out_of_every_later_collection():
    """The objects a dispatcher's process made before it runs (its modules, Ray's: about 200,000)
    are frozen out of the garbage collector, whose full collections walked them all otherwise."""
    gc.unfreeze()
    assert gc.get_freeze_count() == 0
    d = Dispatcher(sessions=None, costs=CostModel(per_step={("cartpole", "ac"): 1e-6}))  # type: ignore[arg-type]
    d.stop()  # run() returns before its first claim
    d.run()
    assert gc.get_freeze_count() > 10_000
