"""Trials that share a workspace (``core.workspace``) give the results of fresh ones, bit for
bit: a table handed back is reset on the rows its trial wrote, and those are all it wrote.
Which trials are lent tables is a matter of cost (``worth_reusing``): the tests of the results
lend them to every trial, of any length."""

import numpy as np
import pytest

from core.params import resolve_params
from core.tiles import make_tile_coder
from core.trial import build_learners, plan_learners, run_trial_recorded
from core.workspace import Workspace

# of different shapes, initial weights and trace decays, with terminal resets, one after another and
# coming back to a shape used before (a table kept across another), ending at steps that are and are not
# a commit's (multiples of 16)
SEQUENCE = [
    ("cartpole", "double_ac", {"lambda_theta": 0.9375}, 3000, 0),
    ("cartpole", "double_ac", {"lambda_theta": 0.9375}, 2999, 1),
    ("cartpole", "catv", {"truncated": True}, 3000, 2),
    ("cartpole", "double_ac", {"lambda_theta": 0.75, "alpha_theta": 0.1}, 1000, 3),
    ("mountaincar", "catv", {"alpha_w": 0.1, "alpha_theta": 0.1, "lambda_theta": 0}, 20000, 4),
    ("mountaincar", "catv", {"alpha_w": 0.1, "alpha_theta": 0.1, "lambda_theta": 0}, 5003, 5),
    ("cartpole", "catv", {"truncated": True, "n_types": 3}, 2000, 6),
    ("cartpole", "double_ac", {"lambda_theta": 0.9375}, 3000, 7),
    ("pendulum", "ac", {"lambda_theta": 0}, 3000, 8),
    ("cartpole", "double_ac", {"lambda_theta": 0.9375}, 100, 9),
]


@pytest.fixture
def lent_to_every_trial(monkeypatch):
    monkeypatch.setattr("core.trial.worth_reusing", lambda *_: True)


def test_trials_sharing_a_workspace_give_the_results_of_fresh_ones(lent_to_every_trial):
    workspace = Workspace()
    for env, algorithm, params, steps, seed in SEQUENCE:
        shared, shared_actions = run_trial_recorded(env, algorithm, params, steps, seed, 20, record=True,
                                                    workspace=workspace)
        fresh, fresh_actions = run_trial_recorded(env, algorithm, params, steps, seed, 20, record=True)
        assert shared.total_return == fresh.total_return and shared.events == fresh.events, (env, algorithm, seed)
        assert np.array_equal(shared.curve, fresh.curve) and np.array_equal(shared_actions, fresh_actions)


def test_a_table_given_back_is_at_its_initial_weights_again():
    r = resolve_params("cartpole", "double_ac", {"lambda_theta": 0.9375})
    coder = make_tile_coder("cartpole", r)
    workspace = Workspace()
    run_trial_recorded("cartpole", "double_ac", {"lambda_theta": 0.9375}, 3000, 0, 10, workspace=workspace)
    plan = plan_learners("double_ac", r, coder)
    lent = build_learners(plan, coder, workspace)
    fresh = build_learners(plan, coder)
    assert lent.tables.critic_w is not fresh.tables.critic_w  # the kept table, lent again
    assert np.array_equal(lent.tables.critic_w, fresh.tables.critic_w)
    assert np.array_equal(lent.tables.actor_w, fresh.tables.actor_w)
    written = lent.tables.written
    assert not written.marked.any() and written.n_rows[0] == 0 and written.upto[0] == -1


class Watching(Workspace):
    """A workspace that notes, for each table handed back, which rows differ from their
    initial weights and which are marked written."""

    def __init__(self) -> None:
        super().__init__()
        self.seen: list[tuple[np.ndarray, np.ndarray]] = []

    def give_back(self, tables) -> None:
        changed = ((tables.critic_w != tables.critic_init).any(axis=1)
                   | (tables.actor_w != tables.actor_init).any(axis=1))
        self.seen.append((changed, tables.written.marked.copy()))
        super().give_back(tables)


def test_the_marks_cover_every_row_a_trial_writes(lent_to_every_trial):
    workspace = Watching()
    for env, algorithm, params, steps, seed in SEQUENCE:
        run_trial_recorded(env, algorithm, params, steps, seed, 10, workspace=workspace)
    for (changed, marked), (env, algorithm, *_) in zip(workspace.seen, SEQUENCE, strict=True):
        assert changed.any() and not (changed & ~marked).any(), (env, algorithm)
        if env == "cartpole":  # a short trial on a large table writes a small part of it
            assert marked.sum() < len(marked) // 4


def test_a_long_trial_gets_fresh_tables_and_marks_nothing():
    workspace = Watching()
    run_trial_recorded("mountaincar", "catv", {}, 200_000, 0, 10, workspace=workspace)
    assert workspace.seen == []  # the workspace was not used
    run_trial_recorded("cartpole", "double_ac", {}, 100, 0, 10, workspace=workspace)
    assert len(workspace.seen) == 1
