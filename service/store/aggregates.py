"""Aggregates of a sweep (summaries, significance, curves) computed once per state of its data.

A sweep's samples are its done trials, and that set only grows: a done trial never changes
and a sweep never gains configurations. So the number of its done trials names its data
exactly, and an aggregate computed for that number stays true until it changes. Readers
polling a running sweep, or a finished one, get the answer without recomputing it.
"""

import threading
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from service.store.models import SweepTrial, Trial, TrialStatus


def done_count(*, session: Session, sweep_id: int) -> int:
    return int(session.scalar(
        select(func.count()).select_from(SweepTrial).join(Trial, Trial.id == SweepTrial.trial_id)
        .where(SweepTrial.sweep_id == sweep_id, Trial.status == TrialStatus.done)) or 0)


class AggregateCache:
    """The last ``size`` aggregates, each under (what, its arguments, the sweeps' done counts)."""

    def __init__(self, size: int = 256) -> None:
        self.size = size
        self._items: OrderedDict[Hashable, Any] = OrderedDict()
        self._lock = threading.Lock()

    def get(self, session: Session, key: tuple[Hashable, ...], sweep_ids: tuple[int, ...],
            compute: Callable[[], Any]) -> Any:
        """``compute()``'s value for ``key`` over the sweeps' data as it is now."""
        full = (*key, tuple(done_count(session=session, sweep_id=s) for s in sweep_ids))
        with self._lock:
            if full in self._items:
                self._items.move_to_end(full)
                return self._items[full]
        value = compute()
        with self._lock:
            self._items[full] = value
            while len(self._items) > self.size:
                self._items.popitem(last=False)
        return value
