"""The environments step for step against Gymnasium's own, and the tile coder against design §2."""

import itertools

import gymnasium as gym
import numpy as np
import pytest

from core import envs
from core.params import resolve_params
from core.tiles import changed_positions, make_tile_coder, tile_cells, tile_indices
from tests.reference.tiles import reference_tiles

N_PAIRS = 10_000


@pytest.mark.parametrize("force_mag", [10.0, 1.0])
def test_cartpole_matches_gymnasium(force_mag):
    rng = np.random.default_rng(1)
    gym_env = gym.make("CartPole-v1").unwrapped
    gym_env.reset(seed=0)
    terminals = 0
    for _ in range(N_PAIRS):
        state = rng.uniform([-2.6, -4, -0.25, -4], [2.6, 4, 0.25, 4])
        action = rng.uniform(-1.5, 1.5)  # a third of them out of [-1, 1]
        gym_env.state = state.copy()
        # Gymnasium pushes with +force_mag on action 1: make that our continuous force
        gym_env.force_mag = force_mag * np.clip(action, -1.0, 1.0)
        gym_env.steps_beyond_terminated = None
        _, _, gym_terminal, _, _ = gym_env.step(1)
        ours, reward, terminal = envs.step("cartpole", state, action, {"force_mag": force_mag})
        assert np.max(np.abs(ours - gym_env.state)) <= 1e-12
        assert terminal == gym_terminal
        assert reward == (-1.0 if terminal else 0.0)
        terminals += terminal
    assert 0.05 * N_PAIRS < terminals < 0.95 * N_PAIRS  # both kinds of step were exercised


def test_mountaincar_matches_gymnasium():
    rng = np.random.default_rng(2)
    gym_env = gym.make("MountainCarContinuous-v0").unwrapped
    gym_env.reset(seed=0)
    wall = terminals = 0
    for n in range(N_PAIRS):
        state = rng.uniform([-1.2, -0.07], [0.6, 0.07])
        if n % 5 == 0:  # at and near the left wall, moving left
            state = np.array([-1.2 + rng.uniform(0, 0.05), -rng.uniform(0, 0.07)])
        if n % 7 == 0:  # near the goal
            state = np.array([rng.uniform(0.4, 0.6), rng.uniform(-0.07, 0.07)])
        action = rng.uniform(-2.0, 2.0)
        gym_env.state = state.copy()
        _, _, gym_terminal, _, _ = gym_env.step(np.array([action]))
        ours, reward, terminal = envs.step("mountaincar", state, action)
        # Gymnasium computes in float64 and stores the state as float32: ours,
        # rounded the same way, is identical, and within that rounding of it
        assert np.array_equal(ours.astype(np.float32), gym_env.state)
        assert np.all(np.abs(ours - gym_env.state) <= np.abs(np.spacing(gym_env.state)))
        assert terminal == gym_terminal
        assert reward == (0.0 if terminal else -1.0)
        wall += ours[0] == -1.2 and ours[1] == 0.0
        terminals += terminal
    assert wall > 100 and terminals > 100


def test_pendulum_matches_gymnasium():
    rng = np.random.default_rng(5)
    gym_env = gym.make("Pendulum-v1").unwrapped
    gym_env.reset(seed=0)
    upright = clipped = 0
    for n in range(N_PAIRS):
        # unwrapped angles several turns out, speeds at and beyond the clip
        state = rng.uniform([-4 * np.pi, -9.0], [4 * np.pi, 9.0])
        if n % 5 == 0:  # near upright
            state[0] = 2 * np.pi * rng.integers(-2, 3) + rng.uniform(-0.2, 0.2)
        action = rng.uniform(-1.5, 1.5)  # a third of them out of [-1, 1]
        gym_env.state = state.copy()
        _, gym_reward, gym_terminal, _, _ = gym_env.step(np.array([2.0 * np.clip(action, -1.0, 1.0)]))
        ours, reward, terminal = envs.step("pendulum", state, action)
        assert np.max(np.abs(ours - gym_env.state)) <= 1e-12
        assert abs(reward - gym_reward) <= 1e-12 and terminal == gym_terminal is False
        _, _, event = envs.environment("pendulum").step(state.copy(), action, envs.constants_of("pendulum"))
        wrapped = (gym_env.state[0] + np.pi) % (2 * np.pi) - np.pi
        assert event == (abs(wrapped) < 0.1)
        upright += event
        clipped += abs(ours[1]) == 8.0
    assert upright > 100 and clipped > 100


def test_pendulum_tiles_see_the_angle_wrapped():
    e, p = envs.environment("pendulum"), envs.constants_of("pendulum")
    out = np.empty(2)
    for theta in (-7.0, -3.5, -0.1, 0.0, 3.0, 3.2, 6.4, 13.0):
        e.observe(np.array([theta, 1.5]), p, out)
        assert out[0] == pytest.approx((theta + np.pi) % (2 * np.pi) - np.pi, abs=1e-15) and out[1] == 1.5
        assert -np.pi <= out[0] < np.pi


@pytest.mark.parametrize("torque_mag", [1.0, 3.0])
def test_acrobot_matches_gymnasium(torque_mag):
    rng = np.random.default_rng(6)
    gym_env = gym.make("Acrobot-v1").unwrapped
    gym_env.reset(seed=0)
    terminals = bounded = 0
    for _ in range(N_PAIRS):
        state = rng.uniform([-np.pi, -np.pi, -4.5 * np.pi, -9.5 * np.pi], [np.pi, np.pi, 4.5 * np.pi, 9.5 * np.pi])
        action = rng.uniform(-1.5, 1.5)
        gym_env.state = state.copy()
        # Gymnasium's torque is AVAIL_TORQUE[action]: one torque, ours
        gym_env.AVAIL_TORQUE = [torque_mag * float(np.clip(action, -1.0, 1.0))]
        _, gym_reward, gym_terminal, _, _ = gym_env.step(0)
        ours, reward, terminal = envs.step("acrobot", state, action, {"torque_mag": torque_mag})
        assert np.max(np.abs(ours - gym_env.state)) <= 1e-12
        assert terminal == gym_terminal and reward == gym_reward == (0.0 if terminal else -1.0)
        terminals += terminal
        bounded += abs(ours[2]) == 4 * np.pi or abs(ours[3]) == 9 * np.pi
    assert 0.02 * N_PAIRS < terminals < 0.98 * N_PAIRS and bounded > 100


def test_step_refuses_unknown_env_parameter():
    with pytest.raises(ValueError, match="force"):
        envs.step("mountaincar", np.zeros(2), 0.0, {"force_mag": 1.0})
    with pytest.raises(ValueError, match="env"):
        envs.step("nowhere", np.zeros(2), 0.0)


@pytest.mark.parametrize(("env", "n_active", "n_features"), [("cartpole", 641, 149_241),
                                                              ("mountaincar", 289, 31_329),
                                                              ("pendulum", 289, 31_329),
                                                              ("acrobot", 641, 73_041)])
def test_tile_counts(env, n_active, n_features):
    coder = make_tile_coder(env, resolve_params(env, "catv"))
    assert coder.n_active == n_active
    assert coder.n_features == n_features
    assert np.sum(coder.weights**2) == pytest.approx(1.0, abs=1e-15)


def test_mountaincar_weights_are_the_spec_test_vector():
    w = make_tile_coder("mountaincar", resolve_params("mountaincar", "catv")).weights
    assert w[0] == 0.5
    assert np.all(w[1:33] == 0.125)
    assert np.all(w[33:] == 0.03125)


def test_binary_features_when_not_normalised():
    r = resolve_params("cartpole", "ac", {"normalize_features": False})
    assert np.all(make_tile_coder("cartpole", r).weights == 1.0)


@pytest.mark.parametrize("env", ["cartpole", "mountaincar", "pendulum", "acrobot"])
@pytest.mark.parametrize("overrides", [{}, {"offsets": 3, "tile_weight_exponent": 1.0}])
def test_tile_indices_equal_plain_python(env, overrides):
    r = resolve_params(env, "ac", overrides)
    coder = make_tile_coder(env, r)
    variables = list(zip(coder.low, coder.high, coder.tiles, strict=True))
    rng = np.random.default_rng(3)
    out = np.empty(coder.n_active, dtype=np.int32)
    for _ in range(300):
        # beyond the ranges too, and exactly on their ends
        state = rng.uniform(coder.low * 1.2, coder.high * 1.2)
        state[rng.random(len(state)) < 0.1] = coder.high[0] if rng.random() < 0.5 else coder.low[0]
        tile_indices(state, coder.low, coder.high, coder.width, coder.tiles, coder.offsets, out)
        idx, weights, n_features = reference_tiles(
            state, variables, coder.offsets, r["tile_weight_exponent"]
        )
        assert np.array_equal(out, idx)
        assert np.allclose(coder.weights, weights, rtol=1e-15, atol=0)
        assert n_features == coder.n_features
        assert out.max() < coder.n_features


def test_every_feature_is_one_tiling_and_cell():
    """The layout numbers each (tiling, cell) once: states covering every cell of every
    offset reach every feature, and no two tilings share one."""
    variables = [(0.0, 1.0, 3), (0.0, 1.0, 2), (0.0, 1.0, 4)]
    k = 3
    grid = [np.linspace(0.0, 1.0, 2 * n * k + 1) for _, _, n in variables]
    seen: dict[int, int] = {}
    for state in itertools.product(*grid):
        idx, _, n_features = reference_tiles(np.array(state), variables, k)
        for position, feature in enumerate(idx):
            assert seen.setdefault(int(feature), position) == position
    assert sorted(seen) == list(range(n_features))


@pytest.mark.parametrize("env", ["cartpole", "mountaincar"])
def test_changed_positions_move_the_indices_to_the_new_state(env):
    """Small moves (a few cells change), large ones and none, against the plain tile coder."""
    r = resolve_params(env, "ac")
    coder = make_tile_coder(env, r)
    variables = list(zip(coder.low, coder.high, coder.tiles, strict=True))
    d, k = len(coder.low), coder.offsets
    rng = np.random.default_rng(4)
    cell, cell_new = np.empty((d, k), dtype=np.int64), np.empty((d, k), dtype=np.int64)
    changed, old = np.empty(coder.n_active, dtype=np.int64), np.empty(coder.n_active, dtype=np.int32)
    moved, n_moved = np.empty((d, k), dtype=np.int64), np.empty(d, dtype=np.int64)
    sizes = []
    for _ in range(300):
        state = rng.uniform(coder.low * 1.1, coder.high * 1.1)
        scale = rng.choice([0.0, 0.01, 0.1, 1.0])
        state_new = state + scale * rng.standard_normal(d) * coder.width
        before, _, _ = reference_tiles(state, variables, k, r["tile_weight_exponent"])
        after, _, _ = reference_tiles(state_new, variables, k, r["tile_weight_exponent"])
        tile_cells(state, coder.low, coder.high, coder.width, coder.tiles, k, cell)
        tile_cells(state_new, coder.low, coder.high, coder.width, coder.tiles, k, cell_new)
        idx = np.array(before, dtype=np.int32)
        m = changed_positions(cell, cell_new, coder.tiles, k, idx, changed, old, moved, n_moved)
        assert np.array_equal(idx, after)
        assert np.array_equal(changed[:m], np.flatnonzero(np.asarray(before) != np.asarray(after)))
        assert np.array_equal(old[:m], np.asarray(before)[changed[:m]])
        sizes.append(m)
    assert 0 in sizes and max(sizes) > coder.n_active // 2 and len(set(sizes)) > 20
