"""Mountain car with a continuous action, as a continuing problem (design §1, thesis §4.3).

| index | observation     | range          | start / reset                   |
|-------|-----------------|----------------|---------------------------------|
| 0     | position p      | [-1.2, 0.6]    | uniform [start_low, start_high] |
| 1     | velocity v      | [-0.07, 0.07]  | 0                               |

Dynamics: Gymnasium's ``MountainCarContinuous-v0``:
``v += clip(a, -1, 1) * power - gravity * cos(3 p)``, ``v = clip(v, -max_speed, max_speed)``,
``p += v``, ``p = clip(p, min_position, max_position)``, and ``v = 0`` if ``p`` sits on the
left wall moving left.  Goal: ``p >= goal_position and v >= goal_velocity``; reward
-1 every step, 0 on the step that reaches the goal (then the caller resets).
Source: gymnasium/envs/classic_control/continuous_mountain_car.py.
"""

import math
from typing import NamedTuple

from core.compiled import compiled


class MountainCarParams(NamedTuple):
    power: float = 0.0015
    gravity: float = 0.0025
    max_speed: float = 0.07
    min_position: float = -1.2
    max_position: float = 0.6
    goal_position: float = 0.45
    goal_velocity: float = 0.0
    start_low: float = -0.6
    start_high: float = -0.4


STATE_NAMES = ("position", "velocity")


@compiled
def mountaincar_step(state, action, p):
    """One step of ``state``, in place (a trial allocates nothing per step); returns (reward, terminal)."""
    power, gravity, max_speed, min_position, max_position = p[0], p[1], p[2], p[3], p[4]
    position, velocity = state[0], state[1]
    force = min(max(action, -1.0), 1.0)
    velocity += force * power - gravity * math.cos(3 * position)
    if velocity > max_speed:
        velocity = max_speed
    if velocity < -max_speed:
        velocity = -max_speed
    position += velocity
    if position > max_position:
        position = max_position
    if position < min_position:
        position = min_position
    if position == min_position and velocity < 0:
        velocity = 0.0
    state[0] = position
    state[1] = velocity
    terminal = position >= p[5] and velocity >= p[6]
    return (0.0 if terminal else -1.0), terminal


@compiled
def mountaincar_reset(rng, p, state):
    """Write a start state into ``state``: position uniform in [start_low, start_high], velocity 0 (1 draw)."""
    state[0] = p[7] + (p[8] - p[7]) * rng.random()
    state[1] = 0.0
