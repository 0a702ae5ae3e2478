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
from collections.abc import Mapping
from typing import Any, NamedTuple

from core.checks import finite, non_negative, positive
from core.compiled import compiled
from core.envs.environment import Environment, TileVariable
from core.errors import ParameterError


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


@compiled
def mountaincar_step(state, action, p):
    """One step of ``state``, in place (a trial allocates nothing per step); returns
    (reward, terminal, event): reaching the goal is all three."""
    power, gravity, max_speed, min_position, max_position = p.power, p.gravity, p.max_speed, p.min_position, \
        p.max_position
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
    terminal = position >= p.goal_position and velocity >= p.goal_velocity
    return (0.0 if terminal else -1.0), terminal, terminal


@compiled
def mountaincar_reset(rng, p, state):
    """Write a start state into ``state``: position uniform in [start_low, start_high], velocity 0 (1 draw)."""
    state[0] = p.start_low + (p.start_high - p.start_low) * rng.random()
    state[1] = 0.0


def _relations(r: Mapping[str, Any]) -> None:
    if not r["min_position"] < r["max_position"]:
        raise ParameterError("max_position", "must be greater than min_position", relation=True)
    if not r["start_low"] <= r["start_high"]:
        raise ParameterError("start_high", "must be at least start_low", relation=True)


ENVIRONMENT = Environment(
    name="mountaincar",
    doc="drive an underpowered car up a hill; -1 every step until the goal",
    constants=MountainCarParams,
    checks={
        "power": (positive, "acceleration of the action 1"),
        "gravity": (non_negative, "the hill's pull: gravity * cos(3 p) per step"),
        "max_speed": (positive, "|v| is clipped to this"),
        "min_position": (finite, "left wall"),
        "max_position": (finite, "right end of the track"),
        "goal_position": (finite, "the goal: p at least this"),
        "goal_velocity": (finite, "the goal: v at least this"),
        "start_low": (finite, "start positions uniform from this"),
        "start_high": (finite, "start positions uniform up to this"),
    },
    variables=(TileVariable("position", -1.2, 0.6, 10), TileVariable("velocity", -0.07, 0.07, 10)),
    offsets=16,
    step=mountaincar_step,
    reset=mountaincar_reset,
    events="goals reached (higher is better)",
    action="acceleration = power * clip(a, -1, 1)",
    type_split="accelerate left or accelerate right",
    relations=_relations,
)
