"""Weight tables kept from one trial to the next, so that a short trial does not pay for
megabytes of fresh weights.

Cart pole's tile coder has 149,241 features: its double actor-critic's nine learners hold
11 MB, written afresh for every trial -- about half of what a 10,000-step trial costs
outside its loop, more than the loop itself in a tiny one.  A trial writes only the rows of
the features its states had (``core.traces.Written`` marks them as it goes), so a table
handed back is reset on those rows alone and lent to the next trial of the same shape,
every weight again at its initial value: the same results bit for bit
(tests/core/test_workspace.py).  A workspace belongs to whoever runs the trials one after
another (``worker.tasks.run_batch``: one per batch); it is not shared between threads.
"""

from typing import NamedTuple

import numpy as np

from core.traces import Written, forget_rows, initial_weights, no_rows_written, reset_rows

KEPT = 2  # table sets kept (of different shapes or initial weights), the last used


class Tables(NamedTuple):
    critic_w: np.ndarray
    actor_w: np.ndarray
    critic_init: np.ndarray  # each critic's initial weight, on every row
    actor_init: np.ndarray  # each actor's
    written: Written


def fresh_tables(n_features: int, critic_init: np.ndarray, actor_init: np.ndarray, marks: bool = False) -> Tables:
    """New tables at the initial weights, nothing written; with ``marks``, the rows a trial
    writes are marked (for a workspace to reset them)."""
    return Tables(initial_weights(n_features, critic_init), initial_weights(n_features, actor_init),
                  critic_init, actor_init, no_rows_written(n_features if marks else 0))


def worth_reusing(steps: int, n_active: int, n_features: int) -> bool:
    """Whether a trial's tables are worth lending from a workspace: marking the rows it writes
    costs about an operation per feature that enters a state, at most ``n_active`` a step,
    against the weights that fresh tables write, ``n_features`` times at least 3 learners (a
    critic, a mean, a spread).  A long trial (mountain car's million steps) would pay for the
    marks many times over."""
    return steps * n_active <= 8 * 3 * n_features


class Workspace:
    """Tables lent to one trial at a time and given back after it: the last ``KEPT`` sets."""

    def __init__(self) -> None:
        self._idle: dict[tuple, Tables] = {}  # by shape and initial weights, oldest first

    def lend(self, n_features: int, critic_init: np.ndarray, actor_init: np.ndarray) -> Tables:
        """Tables at the initial weights, nothing written: kept ones where they fit, else new."""
        kept = self._idle.pop(_key(n_features, critic_init, actor_init), None)
        return kept if kept is not None else fresh_tables(n_features, critic_init, actor_init, marks=True)

    def give_back(self, tables: Tables) -> None:
        """Reset the rows a trial wrote and keep the tables for the next trial of their shape."""
        reset_rows(tables.critic_w, tables.written, tables.critic_init)
        reset_rows(tables.actor_w, tables.written, tables.actor_init)
        forget_rows(tables.written)
        key = _key(tables.critic_w.shape[0], tables.critic_init, tables.actor_init)
        self._idle.pop(key, None)
        self._idle[key] = tables
        while len(self._idle) > KEPT:
            self._idle.pop(next(iter(self._idle)))


def _key(n_features: int, critic_init: np.ndarray, actor_init: np.ndarray) -> tuple:
    return n_features, critic_init.tobytes(), actor_init.tobytes()
