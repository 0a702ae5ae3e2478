"""The dispatcher: claims pending trials, keeps a bounded number of tasks in flight on Ray,
and records each result as it finishes.

A trial's path: ``claim_pending_trials`` -> a batch of ``run_trials_task.remote`` ->
``ray.wait`` -> ``record_result`` (or ``record_failure`` with the error message), the
results of every task that finished together in one transaction.  Trials are packed into
tasks of about ``batch_seconds`` of estimated work (``core.costs``, learnt from the
trials that finish), fewer when there is not enough work to keep every CPU busy; a long
trial goes alone.  Leases of the trials claimed and in flight are renewed while they run; a
dispatcher that dies stops renewing, and its trials go back to pending when their lease
ends (``requeue_expired``).
"""

import functools
import logging
import os
import signal
import socket
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import Future
from contextlib import contextmanager
from dataclasses import dataclass, field

import ray
from ray.exceptions import RayTaskError
from sqlalchemy.orm import Session, sessionmaker

from core.costs import CostModel
from service.heap import settle_heap
from service.store import queue
from service.store.costs import model as measured_costs
from service.store.engine import DATABASE_ERRORS, session_scope
from worker.tasks import run_trials_task, warm_up_task

log = logging.getLogger("mlsweep.dispatcher")
OUTAGE_RETRY_SECONDS = 1.0  # how often a database that does not answer is tried again
CAPACITY_SECONDS = 10.0
MAX_CLAIM = 2000  # trials claimed in one transaction at most


def default_worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def start_ray(address: str | None, num_cpus: int | None = None) -> bool:
    """Connect to the cluster at ``address`` (or RAY_ADDRESS), or start an embedded local Ray;
    False when this process was connected already (whoever connected it stops it)."""
    if ray.is_initialized():
        return False
    address = address or os.environ.get("RAY_ADDRESS") or None
    kwargs: dict = {"include_dashboard": False, "log_to_driver": False, "configure_logging": False}
    # ray.init (in the main thread) replaces the SIGTERM handler with an abrupt exit; keep
    # the process's own (uvicorn's graceful shutdown in `mlsweep serve`)
    sigterm = signal.getsignal(signal.SIGTERM) if threading.current_thread() is threading.main_thread() else None
    if address:
        ray.init(address=address, **kwargs)
    else:  # a new local instance, even where `ray start` left a cluster behind on this machine
        ray.init(address="local", num_cpus=num_cpus, **kwargs)
        # its worker processes start with their first task: started now, they are ready
        # when the first trials come (not waited for; their outcome is not needed)
        for _ in range(int(ray.cluster_resources().get("CPU", 0))):
            warm_up_task.remote().future().add_done_callback(_warm_up_done)
    if sigterm is not None:
        signal.signal(signal.SIGTERM, sigterm)
    return True


def _warm_up_done(future: Future) -> None:
    """A warm-up that failed is said (its worker's first trial then pays for the start)."""
    if not future.cancelled() and (error := future.exception()) is not None:
        cause = error.cause if isinstance(error, RayTaskError) else error
        log.warning("a Ray worker's warm-up failed, its first trial will start slower: %s: %s",
                    type(cause).__name__, cause)


def stop_ray() -> None:
    """Disconnect from the cluster; an embedded Ray is shut down with every process it started."""
    ray.shutdown()


@dataclass
class Dispatcher:
    sessions: sessionmaker[Session]
    name: str = field(default_factory=default_worker_name)
    lease_seconds: float = 60.0
    poll_seconds: float = 0.2
    # the only dispatcher on this database (SQLite): trials left running by a killed
    # predecessor go back to pending at once instead of at the end of their lease
    exclusive: bool = False
    in_flight_per_cpu: float = 2.0  # tasks
    # the estimated work of a task of small trials: Ray's turn from one task to the next costs
    # 1-6 ms of a worker's time, which half-second tasks pay half as often as quarter-second ones
    batch_seconds: float = 0.5
    max_batch: int = 500  # trials in one task at most
    on_result: Callable[[int], None] | None = None
    costs: CostModel = field(default_factory=CostModel)
    _in_flight: dict = field(default_factory=dict)  # ObjectRef -> the batch (list of ClaimedTrial)
    # claimed, not yet sent (how many: ``_wanted``), so that a finished task is replaced at
    # once, without waiting for the database
    _claimed: deque = field(default_factory=deque)
    # finished, not stored yet (the database did not answer): stored when it does
    _unrecorded: list = field(default_factory=list)
    _down_since: float | None = None  # when the database stopped answering (monotonic)
    _last_try: float = 0.0
    _capacity: tuple[int, float] | None = None  # (capacity, when it was looked up)
    _last_estimate: float | None = None  # of the last trial claimed
    # when a claim last found fewer pending trials than it asked for (monotonic): none are asked
    # for again until a nudge or a poll later (a query per finished task, for nothing, otherwise)
    _drained_at: float | None = None
    _stopping: threading.Event = field(default_factory=threading.Event)
    _nudged: threading.Event = field(default_factory=threading.Event)  # ends an idle wait early

    def nudge(self) -> None:
        """New work is in the database: claim now instead of at the end of the idle wait (an API
        in this process calls it after a submit)."""
        self._nudged.set()

    def stop(self) -> None:
        """End ``run`` at once, from its idle wait too; trials in flight are left to their lease
        (safe in a signal handler)."""
        self._stopping.set()
        self._nudged.set()

    def stopped(self, timeout: float = 0.0) -> bool:
        """Whether ``stop`` was called, waiting up to ``timeout`` seconds for it."""
        return self._stopping.wait(timeout)

    def capacity(self) -> int:
        """Tasks to keep in flight: about twice the cluster's CPUs, looked up again every
        ``CAPACITY_SECONDS`` (a node may join or leave; asking Ray costs the service's process time)."""
        now = time.monotonic()
        if self._capacity is None or now - self._capacity[1] > CAPACITY_SECONDS:
            cpus = ray.cluster_resources().get("CPU", 1.0)
            self._capacity = (max(1, int(round(self.in_flight_per_cpu * cpus))), now)
        return self._capacity[0]

    def recover(self) -> None:
        """Once, before dispatching: take back what a stopped dispatcher left running."""
        with session_scope(self.sessions) as session:
            n = queue.requeue_expired(session=session, every_lease=self.exclusive)
        if n:
            log.info("requeued %d trials left running by a stopped dispatcher", n)

    def run(self) -> None:
        """Dispatch until ``stop`` is called; trials still in flight then are left to their lease.

        While the database cannot be reached, trials in flight go on and their results are
        kept (``_unrecorded``) until it answers again; nothing new is claimed meanwhile.
        """
        settle_heap()
        last_renew = last_requeue = time.monotonic()
        if not self.costs.per_step:  # start from what this database's finished trials measured
            self._with_database(self._learn_costs)
        while not self.stopped():
            capacity = self.capacity()
            self._submit(capacity)
            if self._in_flight:
                self._unrecorded += self._wait(timeout=self.poll_seconds)
            self._submit(capacity)
            now = time.monotonic()
            # renew first: after an outage it is the probe, so that what we hold is ours
            # again before anything (our own requeue included) could take it back
            if (self._down_since is not None or now - last_renew > self.lease_seconds / 3) \
                    and self._with_database(self._renew):
                last_renew = now
            if self._unrecorded:
                self._with_database(self._record)
            if now - last_requeue > min(5.0, self.lease_seconds / 2) and self._with_database(self._requeue):
                last_requeue = now
            held = len(self._claimed) + sum(len(batch) for batch in self._in_flight.values())
            wanted = self._wanted(capacity)
            if held < wanted and self._down_since is None and self._claim_due(now):
                self._with_database(functools.partial(self._claim, min(MAX_CLAIM, wanted - held)))
            if not self._in_flight and not self._claimed:
                self._nudged.wait(self.poll_seconds if self._down_since is None else OUTAGE_RETRY_SECONDS)
                self._nudged.clear()
                self._drained_at = None  # the poll: ask again

    def _with_database(self, work: Callable[[], None]) -> bool:
        """Run ``work`` (its own transaction); a database that cannot answer is logged once
        per outage and tried again later, not an error of the dispatcher."""
        if self._down_since is not None and time.monotonic() - self._last_try < OUTAGE_RETRY_SECONDS:
            return False
        self._last_try = time.monotonic()
        try:
            work()
        except DATABASE_ERRORS as e:
            if self._down_since is None:
                self._down_since = time.monotonic()
                log.warning("the database does not answer (%s); %d results kept until it does",
                            str(e).splitlines()[0], len(self._unrecorded))
            return False
        if self._down_since is not None:
            log.warning("the database answers again after %.0f s", time.monotonic() - self._down_since)
            self._down_since = None
        return True

    def _learn_costs(self) -> None:
        with session_scope(self.sessions) as session:
            self.costs = measured_costs(session)

    def _requeue(self) -> None:
        with session_scope(self.sessions) as session:
            queue.requeue_expired(session=session)

    def _claim_due(self, now: float) -> bool:
        """Whether to ask for pending trials: unless the last claim drained the queue, less than
        ``poll_seconds`` ago and with no nudge since (a nudge is taken here)."""
        nudged = self._nudged.is_set()
        self._nudged.clear()
        return nudged or self._drained_at is None or now - self._drained_at >= self.poll_seconds

    def _claim(self, limit: int) -> None:
        with session_scope(self.sessions) as session:
            claimed = queue.claim_pending_trials(
                session=session, worker=self.name, limit=limit, lease_seconds=self.lease_seconds)
        self._drained_at = time.monotonic() if len(claimed) < limit else None
        self._claimed.extend(claimed)
        if claimed:
            self._last_estimate = self._estimate(claimed[-1])

    def _estimate(self, c: queue.ClaimedTrial) -> float:
        return self.costs.estimate(c.env, c.algorithm, c.steps)

    def _wanted(self, capacity: int) -> int:
        """Trials to hold, in flight and claimed: one per task slot of trials that go alone (a
        dispatcher that held more would keep them from another that has free CPUs); of small
        trials, two tasks' worth per slot, so that a finished task is followed at once. At the
        size of the trials claimed last; one per slot while nothing is known."""
        estimate = self._estimate(self._claimed[-1]) if self._claimed else self._last_estimate
        return self.holding(capacity, estimate)

    def holding(self, capacity: int, estimate: float | None) -> int:
        """Trials held for ``capacity`` task slots of trials estimated at ``estimate`` seconds each."""
        per_task = 1 if estimate is None else self._per_task(estimate)
        return capacity * per_task * (2 if per_task > 1 else 1)

    def _per_task(self, estimate: float) -> int:
        return max(1, min(self.max_batch, int(self.batch_seconds / max(estimate, 1e-9))))

    def _submit(self, capacity: int) -> None:
        if not self._claimed or len(self._in_flight) >= capacity:
            return
        work = sum(self._estimate(c) for c in self._claimed)
        cpus = max(1, round(capacity / self.in_flight_per_cpu))
        while self._claimed and len(self._in_flight) < capacity:
            # no more than a free slot's share of what is claimed and not yet sent, nor a CPU's:
            # every free slot gets work, and as a sweep's last trials are sent its tasks shrink
            # by halves (guided self-scheduling), so that the CPUs finish together instead of
            # one waiting for another's last full task
            target = min(self.batch_seconds, work / max(capacity - len(self._in_flight), cpus))
            batch = [self._claimed.popleft()]
            cost = self._estimate(batch[0])
            while (self._claimed and len(batch) < self.max_batch
                   and cost + (nxt := self._estimate(self._claimed[0])) <= target * (1 + 1e-9)):  # even shares
                batch.append(self._claimed.popleft())
                cost += nxt
            work -= cost
            self._in_flight[run_trials_task.remote(batch)] = batch

    def _wait(self, timeout: float) -> list[tuple[int, dict | None, str | None]]:
        refs = list(self._in_flight)
        # wait for the first to finish, then take every other one that is ready too
        first, _ = ray.wait(refs, num_returns=1, timeout=timeout)
        if not first:
            return []
        ready, _ = ray.wait(refs, num_returns=len(refs), timeout=0)
        finished: list[tuple[int, dict | None, str | None]] = []
        for ref in ready:
            batch = self._in_flight.pop(ref)
            try:
                out = ray.get(ref)
            except RayTaskError as e:  # the task itself raised (not a trial: those are outcomes)
                finished += [(c.trial_id, None, f"{type(e.cause).__name__}: {e.cause}") for c in batch]
                continue
            except Exception as e:  # noqa: BLE001 - retries exhausted (worker died repeatedly)
                finished += [(c.trial_id, None, f"{type(e).__name__}: {e}") for c in batch]
                continue
            for c, o in zip(batch, out["outcomes"], strict=True):
                if o.result is None:
                    finished.append((o.trial_id, None, o.error))
                    continue
                finished.append((o.trial_id, {"result": o.result, "node_id": out["node_id"],
                                              "wall_seconds": o.wall_seconds}, None))
                # the steps' CPU time: what the trial costs whatever else the machine runs
                self.costs.observe(c.env, c.algorithm, c.steps, o.result.cpu_seconds or o.result.seconds,
                                   setup_seconds=o.wall_seconds - o.result.seconds)
        return finished

    def _record(self) -> None:
        """Store every finished trial not stored yet, in one transaction (idempotent: a
        result stored before a failed commit is not stored twice)."""
        finished = list(self._unrecorded)
        with session_scope(self.sessions) as session:
            queue.record_results(session=session, results=[(trial_id, out["result"], out["node_id"])
                                                           for trial_id, out, _ in finished if out is not None])
            for trial_id, out, error in finished:
                if out is None:
                    queue.record_failure(session=session, trial_id=trial_id, error=error or "unknown error")
            queue.refresh_statuses_of_trials(session=session, trial_ids=[t for t, _, _ in finished])
        del self._unrecorded[:len(finished)]
        if self.on_result:
            for trial_id, _, _ in finished:
                self.on_result(trial_id)

    def _renew(self) -> None:
        held = [c.trial_id for batch in self._in_flight.values() for c in batch] + [c.trial_id for c in self._claimed]
        if not held and self._down_since is None:
            return  # after an outage it asks all the same: the probe of whether the database is back
        with session_scope(self.sessions) as session:
            queue.renew_lease(session=session, trial_ids=held, worker=self.name, lease_seconds=self.lease_seconds)


class DispatcherThread:
    """A dispatcher in a thread of its own (inside ``mlsweep serve``)."""

    def __init__(self, dispatcher: Dispatcher) -> None:
        self.dispatcher = dispatcher
        self.thread = threading.Thread(target=self._run, name="dispatcher", daemon=True)

    def _run(self) -> None:
        self.dispatcher.recover()
        while not self.dispatcher.stopped():
            try:
                self.dispatcher.run()
            except Exception:  # a database hiccup must not end the service's dispatching
                log.exception("dispatcher failed; restarting in 2 s")
                self.dispatcher.stopped(2.0)

    def start(self) -> None:
        self.thread.start()

    def join(self, timeout: float | None = None) -> None:
        self.dispatcher.stop()
        self.thread.join(timeout)


@contextmanager
def dispatching(sessions: sessionmaker[Session], lease_seconds: float, exclusive: bool,
                ray_address: str | None = None) -> Iterator[Dispatcher]:
    """A dispatcher in a thread of this process while the context is open, on the cluster at
    ``ray_address`` or an embedded Ray; a Ray it started ends with it, none of its processes left."""
    started = start_ray(ray_address)
    thread = DispatcherThread(Dispatcher(sessions, lease_seconds=lease_seconds, exclusive=exclusive))
    thread.start()
    try:
        yield thread.dispatcher
    finally:
        thread.join(timeout=10)
        if started:
            stop_ray()
