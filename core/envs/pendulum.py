"""The inverted pendulum, swung up and held, as a continuing problem (design §1).

| index | state                             | start                |
|-------|-----------------------------------|----------------------|
| 0     | angle theta (rad, 0 upright; unwrapped) | uniform [-pi, pi] |
| 1     | angular velocity theta_dot        | uniform [-1, 1]      |

Dynamics: Gymnasium's ``Pendulum-v1`` with torque ``u = torque_mag * clip(a, -1, 1)``:
``theta_dot' = clip(theta_dot + (3 g / (2 l) sin(theta) + 3 / (m l^2) u) dt, -max_speed, max_speed)``,
``theta' = theta + theta_dot' dt``.  Reward ``-(norm(theta)^2 + 0.1 theta_dot^2 + 0.001 u^2)``
on the state before the step, ``norm`` wrapping into [-pi, pi).  No terminal state and no
time limit; an event is a step that ends upright (``|norm(theta')| < upright_angle``).
The tiles see theta wrapped.  Source: gymnasium/envs/classic_control/pendulum.py.
"""

import math
from typing import NamedTuple

from core.checks import non_negative, positive
from core.compiled import compiled
from core.envs.environment import Environment, TileVariable


class PendulumParams(NamedTuple):
    gravity: float = 10.0
    mass: float = 1.0
    length: float = 1.0
    dt: float = 0.05
    max_speed: float = 8.0
    torque_mag: float = 2.0  # Gymnasium's max torque
    upright_angle: float = 0.1


@compiled
def angle_normalize(x):
    """x wrapped into [-pi, pi), as Gymnasium's ``angle_normalize``."""
    return ((x + math.pi) % (2 * math.pi)) - math.pi


@compiled
def pendulum_step(state, action, p):
    """One step of ``state``, in place; returns (reward, terminal, event): never terminal,
    an event when it ends upright."""
    theta, theta_dot = state[0], state[1]
    u = p.torque_mag * min(max(action, -1.0), 1.0)
    costs = angle_normalize(theta) ** 2 + 0.1 * theta_dot**2 + 0.001 * (u**2)
    new_dot = theta_dot + (3 * p.gravity / (2 * p.length) * math.sin(theta) + 3.0 / (p.mass * p.length**2) * u) * p.dt
    new_dot = min(max(new_dot, -p.max_speed), p.max_speed)
    new_theta = theta + new_dot * p.dt
    state[0] = new_theta
    state[1] = new_dot
    return -costs, False, abs(angle_normalize(new_theta)) < p.upright_angle


@compiled
def pendulum_reset(rng, p, state):
    """Write a start state into ``state``: theta uniform in [-pi, pi], theta_dot in [-1, 1] (2 draws)."""
    state[0] = -math.pi + 2.0 * math.pi * rng.random()
    state[1] = -1.0 + 2.0 * rng.random()


@compiled
def pendulum_observe(state, p, out):
    """The tiled variables: theta wrapped into [-pi, pi), theta_dot."""
    out[0] = angle_normalize(state[0])
    out[1] = state[1]


ENVIRONMENT = Environment(
    name="pendulum",
    doc="swing a pendulum up and hold it upright; the cost is its angle, speed and torque",
    constants=PendulumParams,
    checks={
        "gravity": (non_negative, "gravity (m/s^2)"),
        "mass": (positive, "mass of the pendulum (kg)"),
        "length": (positive, "length of the pendulum (m)"),
        "dt": (positive, "seconds per step"),
        "max_speed": (positive, "|theta_dot| is clipped to this (rad/s)"),
        "torque_mag": (positive, "torque of the action 1 (N m); Gymnasium's max torque is 2"),
        "upright_angle": (positive, "a step ending within this angle of upright is an event (rad)"),
    },
    variables=(TileVariable("theta", -math.pi, math.pi, 10), TileVariable("theta_dot", -8.0, 8.0, 10)),
    offsets=16,
    step=pendulum_step,
    reset=pendulum_reset,
    observe=pendulum_observe,
    events="steps that end upright (higher is better)",
    action="torque = torque_mag * clip(a, -1, 1)",
    type_split="torque one way or the other",
)
