"""What the plain reference (tests/reference) takes from core, pinned to numbers stated
independently of core (docs/design.md, the thesis): if core moved them, the reference would
move with it and agree with a wrong kernel; these tests would not."""

import math

import numpy as np
import pytest

from core import envs
from core.params import env_params, resolve_params
from core.tiles import make_tile_coder
from core.traces import trace_length
from core.trial import trial_streams


@pytest.mark.parametrize(("lam", "expected"), [(0.9375, 47), (0.75, 11), (0.0, 1), (0.5, 5)])
def test_trace_lengths(lam, expected):
    assert trace_length(lam, 0.05) == expected
    if lam:
        assert expected == math.ceil(math.log(0.05) / math.log(lam))


def test_cart_pole_starts_uniform_in_five_hundredths():
    p = np.array(env_params("cartpole", resolve_params("cartpole", "ac")), dtype=np.float64)
    rng, same = np.random.default_rng(7), np.random.default_rng(7)
    state = np.zeros(4)
    for _ in range(200):
        envs.RESETS["cartpole"](rng, p, state)
        np.testing.assert_allclose(state, -0.05 + 0.1 * same.random(4), rtol=0, atol=1e-15)


def test_mountain_car_starts_uniform_between_minus_six_and_minus_four_tenths_at_rest():
    p = np.array(env_params("mountaincar", resolve_params("mountaincar", "ac")), dtype=np.float64)
    rng, same = np.random.default_rng(8), np.random.default_rng(8)
    state = np.ones(2)
    for _ in range(200):
        envs.RESETS["mountaincar"](rng, p, state)
        assert state[0] == pytest.approx(-0.6 + 0.2 * same.random(), abs=1e-15) and state[1] == 0.0


def test_the_defaults_of_the_thesis_experiments():
    r = resolve_params("cartpole", "double_ac")
    assert (r["alpha_theta"], r["alpha_w"], r["alpha_theta_hat"], r["alpha_w_hat"], r["alpha_r"]) == \
        (0.001, 0.001, 0.01, 0.001, 0.05)
    assert (r["lambda_theta"], r["lambda_w"], r["trace_threshold"], r["n_types"]) == (0.75, 0.9375, 0.05, 2)
    assert (r["force_mag"], r["offsets"]) == (1.0, 10)
    assert [(r[f"low_{v}"], r[f"high_{v}"], r[f"tiles_{v}"]) for v in ("x", "x_dot", "theta", "theta_dot")] == \
        [(-4.8, 4.8, 10), (-4.0, 4.0, 20), (-0.419, 0.419, 10), (-2.75, 2.75, 20)]
    m = resolve_params("mountaincar", "catv")
    assert (m["epsilon"], m["offsets"], m["greedy_type"], m["truncated"]) == (0.1, 16, "argmax", False)
    assert resolve_params("cartpole", "ac")["n_types"] == 1


def test_the_tile_coders_active_features_and_weights():
    """641 and 289 active features; mountain car's weights 0.5, 0.125 and 0.03125 (design §2)."""
    for env, algorithm, n in (("cartpole", "ac", 641), ("mountaincar", "catv", 289)):
        coder = make_tile_coder(env, resolve_params(env, algorithm))
        assert coder.n_active == n
    mc = make_tile_coder("mountaincar", resolve_params("mountaincar", "catv"))
    np.testing.assert_allclose(mc.class_weights, [0.5, 0.125, 0.03125], rtol=1e-15)


def test_the_two_streams_are_the_seed_sequences_two_children():
    agent, env = trial_streams(11)
    a, e = (np.random.Generator(np.random.PCG64(s)) for s in np.random.SeedSequence(11).spawn(2))
    assert agent.random() == a.random() and env.random() == e.random() and agent.random() != env.random()
