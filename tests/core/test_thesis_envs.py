"""The thesis code's environments, written plainly in tests/reference/thesis_code.py, step for step
against Gymnasium's own (its cart pole with a continuous force and the code's angle threshold, its
continuous mountain car in coordinates shifted by 1.2), out-of-range actions included."""

import gymnasium as gym
import numpy as np

from tests.reference.thesis_code import CodeCartPole, CodeMountainCar, Mt19937

N_PAIRS = 10_000


def test_the_codes_cart_pole_is_gymnasiums_with_a_force_of_the_action():
    rng = np.random.default_rng(11)
    gym_env = gym.make("CartPole-v1").unwrapped
    gym_env.reset(seed=0)
    gym_env.theta_threshold_radians = 0.2095
    ours, failures = CodeCartPole(), 0
    for _ in range(N_PAIRS):
        state = rng.uniform([-2.6, -4, -0.25, -4], [2.6, 4, 0.25, 4])
        action = rng.uniform(-1.5, 1.5)
        gym_env.state, ours.state = state.copy(), list(state)
        gym_env.force_mag = float(np.clip(action, -1.0, 1.0))  # Gymnasium pushes +force_mag on action 1
        gym_env.steps_beyond_terminated = None
        _, _, gym_failed, _, _ = gym_env.step(1)
        failed = ours.step(action)
        assert np.max(np.abs(np.array(ours.state) - gym_env.state)) <= 1e-12
        assert failed == gym_failed
        failures += failed
    assert 0.05 * N_PAIRS < failures < 0.95 * N_PAIRS


def test_the_codes_mountain_car_is_gymnasiums_shifted_by_1_2():
    rng = np.random.default_rng(12)
    gym_env = gym.make("MountainCarContinuous-v0").unwrapped
    gym_env.reset(seed=0)
    gym_env.goal_velocity = -np.inf  # the code has no condition on the velocity at the goal
    ours, goals, wall = CodeMountainCar(), 0, 0
    for n in range(N_PAIRS):
        state = rng.uniform([-1.2, -0.07], [0.6, 0.07])
        if n % 5 == 0:
            state = np.array([-1.2 + rng.uniform(0, 0.05), -rng.uniform(0, 0.07)])
        if n % 7 == 0:
            state = np.array([rng.uniform(0.4, 0.6), rng.uniform(-0.07, 0.07)])
        action = rng.uniform(-2.0, 2.0)
        gym_env.state = state.copy()
        ours.state = [state[0] + 1.2, state[1]]
        _, _, gym_goal, _, _ = gym_env.step(np.array([action]))
        goal = ours.step(action)
        # Gymnasium stores float32; the shift costs the last bits of a float64
        assert abs(ours.state[0] - 1.2 - gym_env.state[0]) <= 1e-6 and abs(ours.state[1] - gym_env.state[1]) <= 1e-7
        assert goal == gym_goal or abs(ours.state[0] - 1.65) < 1e-12
        goals += goal
        wall += ours.state == [0.0, 0.0]
    assert goals > 100 and wall > 100


def test_the_codes_mountain_car_always_starts_at_0_6():
    rng, car = Mt19937(3), CodeMountainCar()
    starts = set()
    for _ in range(1000):
        car.reset(rng)
        starts.add(tuple(car.state))
    assert starts == {(0.6, 0.0)}


def test_the_codes_cart_pole_draws_its_resets_in_order_from_the_closed_interval():
    a, b, pole = Mt19937(4), Mt19937(4), CodeCartPole()
    pole.reset(a)
    assert pole.state == [b.draw() / Mt19937.MAX * 0.1 - 0.05 for _ in range(4)]
