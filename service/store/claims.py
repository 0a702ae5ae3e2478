"""A claimed trial as the dispatcher sends it to Ray: plain data, in a module of its own so that
a Ray worker process, which unpickles it, starts without the database layer (SQLAlchemy and the
queue's queries were 0.19 s of every worker process's start, before its first trial)."""

from typing import Any, NamedTuple


class ClaimedTrial(NamedTuple):
    """A claimed trial with what running it needs (a tuple: a claim builds hundreds at once)."""

    trial_id: int
    config_id: int
    seed: int
    env: str
    algorithm: str
    params: dict[str, Any]
    steps: int
    curve_points: int
