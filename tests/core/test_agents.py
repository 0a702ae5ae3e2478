"""The compiled agents against the plain reference of tests/reference/agents.py."""

import numpy as np
import pytest

from core.trial import run_trial_recorded
from tests.reference.agents import reference_trial

# Long enough for hundreds of failures or goals.  Not much longer on cart pole: the
# policy is piecewise constant in the state (tiles) while the pole is unstable, so
# two runs that differ in the last bit of an action drift apart in the state by a
# factor e every ~11 steps of a long balance, until a tile boundary falls between
# them and their actions part (seen after a 250-step balance at step 1878 of one
# case) -- a property of the problem, which any two correct implementations share.
STEPS = 1500
# the pendulum's rewards and TD errors are real numbers: the two implementations' different
# summation orders part in the last bits at once, and the gap grows (1e-11 by step 800 at
# the default steps; at alpha_w 0.05 and alpha_theta 0.1 a type choice differs by then),
# so it is compared over fewer steps, at the default step sizes.  The acrobot is chaotic:
# two runs whose actions differ in the last bit (a different order of summation) reach a
# different tile within a few hundred steps, as cart pole's do in a long balance
STEPS_OF = {"pendulum": 500, "acrobot": 250}
# mountain car reaches its usual goal only after many thousand steps: a nearer
# goal and larger steps exercise its terminal transitions within a short test
BASE = {
    "cartpole": {},
    "mountaincar": {"alpha_w": 0.05, "alpha_theta": 0.1, "alpha_r": 0.0005, "goal_position": -0.3},
    # the acrobot reaches its goal often with twenty times its default torque, and each reset
    # ends a swing before its chaos parts the two implementations (the pendulum has no
    # terminal transition)
    "pendulum": {},
    "acrobot": {"alpha_w": 0.05, "alpha_theta": 0.1, "torque_mag": 20.0},
}


def base(env, algorithm):
    """The test's fixed parameters.

    On mountain car (reward -1 every step, so delta_hat < 0 for a long while) the
    type level's softmax step on 289 binary features, 289 * alpha_theta_hat * |delta_hat|,
    makes its update expanding: two runs that differ in the last bit double their
    difference every step, and the type choices of any two correct implementations
    part within a hundred steps.  The weighted type features keep it contracting, and
    the binary ones are compared on cart pole, where delta_hat is small.  The same holds of
    the pendulum, whose costs are larger still.
    """
    if env in ("mountaincar", "pendulum") and algorithm == "double_ac":
        return {**BASE[env], "type_features": "weighted"}
    return BASE[env]
LAMBDAS = [0.0, 0.75, 0.9375]


def assert_same_trial(env, algorithm, params, steps=STEPS, seed=11):
    steps = min(steps, STEPS_OF.get(env, steps))
    fast, record = run_trial_recorded(env, algorithm, params, steps, seed, 10, record=True)
    total, events, curve, ref_record = reference_trial(env, algorithm, params, steps, seed, 10)
    assert np.array_equal(record[:, 0], ref_record[:, 0]), "a different action type was chosen"
    np.testing.assert_allclose(record[:, 1], ref_record[:, 1], rtol=1e-9, atol=1e-12)
    # the pendulum's rewards are not whole numbers: its actions' last bits reach the sum
    assert fast.total_return == pytest.approx(total, rel=1e-9, abs=0)
    assert fast.events == events
    np.testing.assert_allclose(fast.curve, curve, rtol=1e-9)
    return fast


def _cases():
    for env in ("cartpole", "mountaincar", "pendulum", "acrobot"):
        for algorithm in ("ac", "catv", "double_ac"):
            for truncated in (False, True):
                # the new problems at both ends of the decays (the trace code is the same for every env)
                for lam in LAMBDAS if env in ("cartpole", "mountaincar") else (0.0, 0.9375):
                    yield env, algorithm, {"truncated": truncated, "lambda_w": lam, "lambda_theta": lam}


@pytest.mark.parametrize(("env", "algorithm", "params"), list(_cases()))
def test_agent_equals_reference(env, algorithm, params):
    result = assert_same_trial(env, algorithm, {**base(env, algorithm), **params})
    assert result.events > 0 or env == "pendulum"  # the terminal transition was exercised


@pytest.mark.parametrize("env", ["cartpole", "mountaincar", "pendulum", "acrobot"])
@pytest.mark.parametrize("algorithm", ["catv", "double_ac"])
@pytest.mark.parametrize("n_types", [1, 3])
@pytest.mark.parametrize("truncated", [False, True])
def test_agent_equals_reference_with_n_types(env, algorithm, n_types, truncated):
    assert_same_trial(env, algorithm, {**base(env, algorithm), "n_types": n_types, "truncated": truncated,
                                       "lambda_theta": 0.75, "lambda_w": 0.9375}, steps=1000)


@pytest.mark.parametrize(
    "params",
    [
        {"reset_value": "zero"},
        {"actor_step_scaling": "none"},
        {"type_features": "weighted"},
        {"normalize_features": False, "alpha_w": 1e-4, "alpha_theta": 1e-4},
        {"trace_threshold": 0.001, "lambda_w": 0.99, "lambda_theta": 0.5},
        {"alpha_theta_hat": 0.05, "alpha_w_hat": 0.0005},
    ],
)
def test_options_equal_reference(params):
    assert_same_trial("cartpole", "double_ac", params, steps=1000)


def test_catv_exploration_extremes_equal_reference():
    for epsilon in (0.0, 1.0):
        assert_same_trial("cartpole", "catv", {"epsilon": epsilon}, steps=1000)


@pytest.mark.parametrize("env", ["cartpole", "mountaincar"])
@pytest.mark.parametrize("n_types", [2, 3])
def test_catv_thesis_greedy_type_equals_reference(env, n_types):
    assert_same_trial(env, "catv", {**base(env, "catv"), "greedy_type": "first", "n_types": n_types}, steps=1000)


def test_catv_thesis_greedy_type_is_first_but_for_exploration():
    params = {"greedy_type": "first", "n_types": 3}
    _, greedy = run_trial_recorded("mountaincar", "catv", {**params, "epsilon": 0.0}, 5000, 3, 10, record=True)
    assert set(greedy[:, 0]) == {0.0}
    _, exploring = run_trial_recorded("mountaincar", "catv", {**params, "epsilon": 0.3}, 20000, 3, 10, record=True)
    counts = np.bincount(exploring[:, 0].astype(int), minlength=3) / 20000
    np.testing.assert_allclose(counts, [0.8, 0.1, 0.1], atol=0.01)  # 1 - eps + eps/3, eps/3, eps/3


def test_ac_is_catv_with_one_type():
    ac, rec_ac = run_trial_recorded("cartpole", "ac", {}, 3000, 5, 10, record=True)
    catv, rec_catv = run_trial_recorded("cartpole", "catv", {"n_types": 1}, 3000, 5, 10, record=True)
    assert ac.total_return == catv.total_return
    assert np.array_equal(rec_ac, rec_catv)


@pytest.mark.parametrize("env", ["cartpole", "mountaincar", "pendulum", "acrobot"])
@pytest.mark.parametrize("n_types", [2, 3])
@pytest.mark.parametrize("extra", [{}, {"truncated": True, "reset_value": "zero"}, {"greedy_type": "first"}])
def test_catv_sarsa_over_types_equals_reference(env, n_types, extra):
    result = assert_same_trial(env, "catv", {**base(env, "catv"), "type_target": "chosen", "n_types": n_types,
                                             **extra}, steps=1000)
    assert result.events > 0 or env == "pendulum"


@pytest.mark.parametrize("env", ["cartpole", "mountaincar", "pendulum", "acrobot"])
@pytest.mark.parametrize("extra", [{}, {"n_types": 3, "truncated": True}, {"reset_value": "zero",
                                                                           "type_features": "weighted"}])
def test_double_ac_with_one_critic_equals_reference(env, extra):
    result = assert_same_trial(env, "double_ac", {**base(env, "double_ac"), "shared_critic": True, **extra},
                               steps=1000)
    assert result.events > 0 or env == "pendulum"


def test_sarsa_over_types_takes_the_type_it_bootstrapped_from():
    """The chosen target changes the TD error, not the draws: with epsilon 0 and the thesis'
    first-type rule both choosers take type 0 throughout and agree step for step; with
    exploration they part."""
    same = {"greedy_type": "first", "epsilon": 0.0}
    _, greedy = run_trial_recorded("cartpole", "catv", same, 2000, 4, 10, record=True)
    _, chosen = run_trial_recorded("cartpole", "catv", {**same, "type_target": "chosen"}, 2000, 4, 10, record=True)
    assert np.array_equal(greedy, chosen) and set(greedy[:, 0]) == {0.0}
    _, greedy = run_trial_recorded("cartpole", "catv", {}, 2000, 4, 10, record=True)
    _, chosen = run_trial_recorded("cartpole", "catv", {"type_target": "chosen"}, 2000, 4, 10, record=True)
    assert not np.array_equal(greedy[:, 0], chosen[:, 0])
