"""What the plain reference (tests/reference) takes from core, pinned to numbers stated
independently of core (docs/design.md, the thesis): if core moved them, the reference would
move with it and agree with a wrong kernel; these tests would not."""

import math

import numpy as np
import pytest

from core.envs import constants_of, environment
from core.params import resolve_params
from core.tiles import make_tile_coder
from core.traces import trace_length
from core.trial import trial_streams


@pytest.mark.parametrize(("lam", "expected"), [(0.9375, 47), (0.75, 11), (0.0, 1), (0.5, 5)])
def test_trace_lengths(lam, expected):
    assert trace_length(lam, 0.05) == expected
    if lam:
        assert expected == math.ceil(math.log(0.05) / math.log(lam))


def starts(env: str, seed: int, n: int = 200) -> list[np.ndarray]:
    reset, p = environment(env).reset, constants_of(env)
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        state = np.full(len(environment(env).variables), 7.0)
        reset(rng, p, state)
        out.append(state)
    return out


def test_cart_pole_starts_uniform_in_five_hundredths():
    same = np.random.default_rng(7)
    for state in starts("cartpole", 7):
        np.testing.assert_allclose(state, -0.05 + 0.1 * same.random(4), rtol=0, atol=1e-15)


def test_mountain_car_starts_uniform_between_minus_six_and_minus_four_tenths_at_rest():
    same = np.random.default_rng(8)
    for state in starts("mountaincar", 8):
        assert state[0] == pytest.approx(-0.6 + 0.2 * same.random(), abs=1e-15) and state[1] == 0.0


def test_pendulum_starts_at_any_angle_turning_at_most_one_radian_a_second():
    same = np.random.default_rng(9)
    for state in starts("pendulum", 9):
        assert state[0] == pytest.approx(-math.pi + 2 * math.pi * same.random(), abs=1e-15)
        assert state[1] == pytest.approx(-1 + 2 * same.random(), abs=1e-15)


def test_acrobot_starts_uniform_in_a_tenth():
    same = np.random.default_rng(10)
    for state in starts("acrobot", 10):
        np.testing.assert_allclose(state, -0.1 + 0.2 * same.random(4), rtol=0, atol=1e-15)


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
    assert (m["type_target"], resolve_params("cartpole", "double_ac")["shared_critic"]) == ("greedy", False)


def test_the_new_problems_defaults():
    """Pendulum: Gymnasium's constants, torque 2, theta and theta_dot in 10 tiles over
    [-pi, pi] and [-8, 8] with 16 offsets; acrobot: Gymnasium's, torque 1, 10 tiles over
    [-pi, pi], [-pi, pi], [-4 pi, 4 pi], [-9 pi, 9 pi] with 10 offsets."""
    p = resolve_params("pendulum", "catv")
    assert (p["gravity"], p["mass"], p["length"], p["dt"], p["max_speed"], p["torque_mag"], p["offsets"]) == \
        (10.0, 1.0, 1.0, 0.05, 8.0, 2.0, 16)
    assert [(p[f"low_{v}"], p[f"high_{v}"], p[f"tiles_{v}"]) for v in ("theta", "theta_dot")] == \
        [(-math.pi, math.pi, 10), (-8.0, 8.0, 10)]
    a = resolve_params("acrobot", "catv")
    assert (a["dt"], a["max_vel_1"], a["max_vel_2"], a["torque_mag"], a["offsets"], a["gravity"]) == \
        (0.2, 4 * math.pi, 9 * math.pi, 1.0, 10, 9.8)
    names = ("theta1", "theta2", "theta1_dot", "theta2_dot")
    assert [(a[f"low_{v}"], a[f"high_{v}"], a[f"tiles_{v}"]) for v in names] == [
        (-math.pi, math.pi, 10), (-math.pi, math.pi, 10), (-4 * math.pi, 4 * math.pi, 10),
            (-9 * math.pi, 9 * math.pi, 10)]


def test_the_tile_coders_active_features_and_weights():
    """641 and 289 active features (acrobot as cart pole, pendulum as mountain car); mountain
    car's weights 0.5, 0.125 and 0.03125 (design §2)."""
    for env, algorithm, n in (("cartpole", "ac", 641), ("mountaincar", "catv", 289), ("pendulum", "catv", 289),
                              ("acrobot", "double_ac", 641)):
        coder = make_tile_coder(env, resolve_params(env, algorithm))
        assert coder.n_active == n
    mc = make_tile_coder("mountaincar", resolve_params("mountaincar", "catv"))
    np.testing.assert_allclose(mc.class_weights, [0.5, 0.125, 0.03125], rtol=1e-15)


def test_the_two_streams_are_the_seed_sequences_two_children():
    agent, env = trial_streams(11)
    a, e = (np.random.Generator(np.random.PCG64(s)) for s in np.random.SeedSequence(11).spawn(2))
    assert agent.random() == a.random() and env.random() == e.random() and agent.random() != env.random()
