"""The service's submit and reads in this process, straight on the results store, with the
answers the HTTP API gives (`mlsweep reproduce` without `--url`: no HTTP inside one process).

``LocalService`` has the methods of ``service.client.Client`` that the command line uses, so
either serves the same code; its dispatcher runs in a thread of this process, on an embedded
Ray, while it is open.  Its trials run on this machine, so its estimates scale the priors by
this machine's speed (``core.costs.machine_scale``: a probe, where the CPU's kind has no priors).
"""

import json
from collections.abc import Callable, Iterator
from contextlib import closing, contextmanager
from dataclasses import replace
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
from sqlalchemy import select

from core.costs import machine_scale
from service.analysis.report import SweepData, fetch
from service.settings import Settings
from service.store import costs, pages, queue, results
from service.store.engine import Store, is_sqlite
from service.store.migrate import head, revision_of, upgrade
from service.store.models import Sweep
from service.store.specs import SweepSpec, expand
from worker.dispatcher import dispatching


class LocalService:
    def __init__(self, store: Store, settings: Settings, after_submit: Callable[[], None] | None = None) -> None:
        self.store = store
        self.settings = settings
        self.after_submit = after_submit  # its dispatcher's nudge: a new sweep is claimed at once

    def submit(self, spec: dict[str, Any]) -> dict[str, Any]:
        parsed = SweepSpec(**spec)
        configs, seeds = expand(parsed, max_trials=self.settings.max_trials)
        with self.store.write() as session:
            sweep_id = queue.enqueue_sweep(session=session, name=parsed.name, spec=parsed.model_dump(mode="json"),
                                           configs=configs, seeds=seeds).id
        with self.store.read() as session:  # outside the write: a probe would hold it up to a second
            created = costs.submitted(session, sweep_id, len(configs), len(configs) * len(seeds), machine_scale)
        if self.after_submit:
            self.after_submit()
        return created

    def sweep(self, sweep_id: int) -> dict[str, Any]:
        with self.store.read() as session:
            return pages.sweep_view(session, pages.get_sweep(session, sweep_id))

    def work(self, sweep_ids: list[int]) -> dict[str, Any]:
        with self.store.read() as session:
            e = costs.estimate(session, sweep_ids, machine_scale)
        return {"sweeps": sweep_ids, "to_run": e.trials, "estimated_seconds": e.seconds}

    def results(self, sweep_id: int) -> list[dict[str, Any]]:
        with self.store.read() as session:
            return results.summaries(session=session, sweep_id=sweep_id)

    def significance(self, sweep_id: int, alpha: float = 0.05) -> dict[str, Any]:
        with self.store.read() as session:
            return {"alpha": alpha, "rows": results.significance(session=session, sweep_id=sweep_id, alpha=alpha)}

    def curves(self, sweep_id: int) -> list[dict[str, Any]]:
        with self.store.read() as session:
            return results.curves(session=session, sweep_id=sweep_id)

    def trials(self, sweep_id: int) -> list[dict[str, Any]]:
        with self.store.read() as session:
            params = pages.sweep_params(session=session, sweep_id=sweep_id)
        return [pages.trial_fields(t, params[t.config_id]) for t in pages.all_trials(self.store.read, sweep_id)]

    def trial_curves(self, sweep_id: int) -> dict[int, np.ndarray]:
        with self.store.read() as session:
            return results.trial_curves(session=session, sweep_id=sweep_id)


@contextmanager
def local_service(db: str, lease_seconds: float = 60.0) -> Iterator[LocalService]:
    """A ``LocalService`` on ``db`` with its dispatcher running, for as long as it is open.  This
    machine's probe for the estimates, where it needs one, is timed first, alone: timed at the
    first submit, beside the first trials, it held the dispatcher's thread for half a second
    (compiled code keeps the GIL), and the first trials started 0.7 s after they were claimed."""
    upgrade(db)
    machine_scale()
    with closing(Store.open(db, pool_size=2)) as store, \
            dispatching(store.writes, lease_seconds, is_sqlite(db)) as dispatcher:
        yield LocalService(store, Settings(db=db, lease_seconds=lease_seconds), dispatcher.nudge)


def committed_sweeps(db: Path, specs: dict[str, Path]) -> dict[str, SweepData]:
    """The newest sweep of each spec in a results database, read without running anything
    (``mlsweep findings``: the committed databases are the findings' data). Read once per
    process while the file and the specs stay as they are (the tests run findings many times)."""
    if not db.is_file():
        raise LookupError(f"no database {db}")
    real = db.resolve()
    stat = real.stat()
    wanted = tuple(sorted((key, str(path), path.read_text()) for key, path in specs.items()))
    return dict(_read_committed(real, stat.st_mtime_ns, stat.st_size, wanted))


@cache
def _read_committed(db: Path, mtime_ns: int, size: int,
                    specs: tuple[tuple[str, str, str], ...]) -> dict[str, SweepData]:
    with closing(Store.open(f"sqlite:///{db}", pool_size=1)) as store:
        at, newest = revision_of(store.engine), head()
        if at != newest:  # read as it is, an older schema would fail on the first missing column
            raise LookupError(f"{db} is at revision {at}, this code's is {newest}: upgrade it first "
                              f"(mlsweep reproduce --out {db.parent} does, or service.store.migrate.upgrade)")
        reader = LocalService(store, Settings(db=f"sqlite:///{db}"))
        with store.read() as session:
            stored = [(s.id, s.spec) for s in session.scalars(select(Sweep).order_by(Sweep.id))]
        out = {}
        for key, path, text in specs:
            wanted = SweepSpec(**json.loads(text)).model_dump(mode="json")
            ids = [sid for sid, spec in stored if spec == wanted]
            if not ids:
                raise LookupError(f"{db} has no sweep of {path}")
            # with each trial's curve: the committed databases are read in process, the curves as stored
            out[key] = replace(fetch(reader, key, ids[-1]), trial_curves=reader.trial_curves(ids[-1]))
        return out
