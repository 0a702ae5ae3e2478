"""The compiled thesis-code agents (core.thesis_code) against their plain reference
(tests/reference/thesis_code.py), step for step: the type chosen exactly, the action sent to 1e-9
(the kernel inverts the normal CDF by its own ndtri, the reference by SciPy's erfcinv: the last
bits differ), the totals and events exactly — with every switch as the code has it, and with each
switch turned off alone."""

import numpy as np
import pytest

from core.thesis_code import SWITCHES, code_trial
from core.thesis_code.mt19937 import draw, fraction, mt19937, uniform
from core.thesis_code.tiles import CODERS, active, code_tiles
from tests.reference import thesis_code as ref

MC = dict(alpha_w=0.01, alpha_theta=0.1, lambda_w=0.9375, lambda_theta=0.75, alpha_r=0.0005, epsilon=0.1,
          truncated=False, alpha_w_hat=0.01, alpha_theta_hat=0.1)
CP = dict(alpha_w=0.01, alpha_theta=0.01, lambda_w=0.9375, lambda_theta=0.75, alpha_r=0.05, epsilon=0.1,
          truncated=False, alpha_w_hat=0.01, alpha_theta_hat=0.1)
STEPS = {"cartpole": 60, "mountaincar": 100}  # the reference's cart pole is slow (641 tilings)
# switches whose path only cart pole takes, or takes within these steps (a failure: mountain car
# reaches no goal in so few)
ON_CARTPOLE = {"tenfold_action", "shared_decay", "no_average_reward", "shared_range", "off_center_mean",
               "terminal_value_zero", "rounded_angle"}


def same_run(env: str, agent: str, p: dict, seed: int = 3) -> tuple[float, int]:
    steps = STEPS[env]
    total, events, curve, record = code_trial(env, agent, p, steps, seed, curve_points=10, record=True)
    want: list[tuple[int, float]] = []
    assert (total, events) == ref.code_trial(env, agent, dict(p), steps, seed, want)
    np.testing.assert_array_equal(record[:, 0], [t for t, _ in want])
    np.testing.assert_allclose(record[:, 1], [a for _, a in want], rtol=1e-9, atol=1e-12)
    return total, events


CASES = [(env, agent, {}) for env in ("cartpole", "mountaincar") for agent in SWITCHES]
CASES += [(env, agent, {"truncated": True}) for env in ("cartpole", "mountaincar") for agent in SWITCHES]
# lambda 0, as the sweeps' actors (and cart pole's shared-decay critics): a window of one vector
CASES += [(env, agent, {"lambda_theta": 0.0}) for env in ("cartpole", "mountaincar") for agent in SWITCHES]
# each switch off alone on one problem: cart pole's own on cart pole, the rest on mountain car (its
# reference is the quicker; the code paths a switch takes are the same on both)
CASES += [("cartpole" if name in ON_CARTPOLE else "mountaincar", agent, {name: False})
          for agent, names in SWITCHES.items() for name in names]
CASES += [("cartpole", agent, {"code_tiles": False}) for agent in SWITCHES]  # its coder differs most there
CASES += [(env, "thesis_catv", {"greedy_nan": False, "ties_backward": False}) for env in ("cartpole", "mountaincar")]
CASES += [("mountaincar", "thesis_double_ac", {"shared_range": False, "unconfined_types": False})]  # confined halves


@pytest.mark.parametrize(("env", "agent", "extra"), CASES,
                         ids=[f"{e}-{a}-{'-'.join(f'{k}={v}' for k, v in x.items()) or 'code'}" for e, a, x in CASES])
def test_the_kernel_equals_the_reference(env, agent, extra):
    p = {**(CP if env == "cartpole" else MC), **extra}
    total, events = same_run(env, agent, p)
    assert events > 0 or env == "mountaincar"  # cart pole fails within these steps: the reset path ran


@pytest.mark.parametrize("agent", list(SWITCHES))
def test_bootstrapping_from_the_reset_state_changes_what_is_learnt(agent):
    p = {**CP, "terminal_value_zero": False}
    assert code_trial("cartpole", agent, p, 3000, 1)[3].size == 0
    off = code_trial("cartpole", agent, p, 3000, 1, record=True)[3]
    on = code_trial("cartpole", agent, CP, 3000, 1, record=True)[3]
    assert not np.array_equal(off, on)


def test_the_switches_are_the_references():
    assert SWITCHES == {"thesis_ac": ref.AC_SWITCHES, "thesis_catv": ref.CATV_SWITCHES,
                        "thesis_double_ac": ref.DAC_SWITCHES}


def test_the_streams_are_std_mt19937s():
    for seed in (0, 1, 5, 2**31 + 7):
        ours, theirs = mt19937(seed), ref.Mt19937(seed)
        assert [int(draw(ours)) for _ in range(1500)] == [theirs.draw() for _ in range(1500)]
        assert [fraction(ours) for _ in range(50)] == [theirs.fraction() for _ in range(50)]
        assert [uniform(ours, -0.3, 0.9) for _ in range(50)] == [theirs.uniform(-0.3, 0.9) for _ in range(50)]


@pytest.mark.parametrize("key", list(CODERS), ids=lambda k: "-".join(k))
def test_the_tile_coders_are_the_references(key):
    coder = {("cartpole", "single"): ref.CARTPOLE_SINGLE, ("cartpole", "multi"): ref.CARTPOLE_MULTI,
             ("mountaincar", "single"): ref.MOUNTAINCAR_SINGLE, ("mountaincar", "multi"): ref.MOUNTAINCAR_MULTI}[key]
    tiles = code_tiles(CODERS[key])
    assert tiles.total == coder.total() and tiles.weights.tolist() == coder.weights()
    rng = np.random.default_rng(0)
    out = np.zeros((1, len(tiles.base)), dtype=np.int64)
    span = np.array([d.width * d.tiles for d in CODERS[key]])
    for _ in range(200):
        state = rng.normal(0, 0.7, len(span)) * span  # beyond the clip now and then
        active(tiles, state, out)
        assert out[0].tolist() == coder.active(tuple(state))


def test_run_trial_runs_the_thesis_agents_with_their_parameters_checked():
    from core import ParameterError, run_trial
    from core.params import resolve_params

    r = resolve_params("cartpole", "thesis_catv", {"alpha_w": 0.01, "greedy_nan": False})
    result = run_trial("cartpole", "thesis_catv", {"alpha_w": 0.01, "greedy_nan": False}, 300, 4, 3)
    total, events, curve, _ = code_trial("cartpole", "thesis_catv", r, 300, 4, 3)
    assert (result.total_return, result.events, result.steps) == (total, events, 300) and events > 0
    np.testing.assert_array_equal(result.curve, curve)
    assert r["shared_exploration"] is True and "fixed_start" not in r  # the switches default to the code's
    with pytest.raises(ParameterError, match="own environments only"):
        run_trial("pendulum", "thesis_ac", {}, 10, 0)
    with pytest.raises(ParameterError, match="epsilon: does not apply"):
        run_trial("cartpole", "thesis_ac", {"epsilon": 0.1}, 10, 0)
    with pytest.raises(ParameterError, match="greedy_nan: must be true or false"):
        run_trial("mountaincar", "thesis_catv", {"greedy_nan": 1}, 10, 0)


@pytest.mark.parametrize("decay", [0.0, 0.5, 0.9375])
def test_the_regrouped_trace_is_the_codes_ring_over_long_runs(decay):
    """The kernel's trace (a sum over the features held, over a running scale that is multiplied
    out below 1e-100, the vector leaving the window subtracted) against the code's plain ring of
    the last L vectors, over 5,000 pushes: long enough for the scale to be multiplied out (every
    ~330 pushes at 0.5), with vectors that share features, empty ones and zero scales."""
    from core.thesis_code.learners import push, step, traces, value
    from core.traces import trace_length

    rng = np.random.default_rng(int(decay * 1000))
    n_features, fw = 40, np.array([0.5, 0.5, 0.5, 0.5])
    tr = traces(1, n_features, len(fw), decay, np.zeros(1))
    length = trace_length(decay, 0.05)
    ring: list[tuple[np.ndarray, float]] = []
    w = np.zeros(n_features)
    pool = [rng.choice(n_features, 4, replace=False) for _ in range(12)]  # as tilings: no repeats in one
    for t in range(5000):
        x = pool[rng.integers(12)]
        n = 0 if rng.random() < 0.05 else 4
        scale = 0.0 if rng.random() < 0.05 else rng.normal()
        delta = rng.normal()
        push(tr, 0, x.reshape(1, 4).astype(np.int64), 0, n, scale, fw)
        step(tr, 0, delta)
        ring = [(x[:n], scale), *ring][:length]
        for j, (v, s) in enumerate(ring):
            w[v] += delta * decay ** j * s * fw[: len(v)]
        if t % 500 == 0:
            np.testing.assert_allclose(tr.w[0], w, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(tr.w[0], w, rtol=1e-9, atol=1e-9)
    probe = np.array([pool[0]], dtype=np.int64)
    assert value(tr, 0, probe, 0, 4, fw) == pytest.approx(float(w[pool[0]] @ fw), rel=1e-9, abs=1e-9)
