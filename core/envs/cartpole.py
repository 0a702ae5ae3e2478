"""Cart pole as a continuing problem (design §1, thesis §4.2).

| index | observation             | start / reset           |
|-------|-------------------------|-------------------------|
| 0     | cart position x (m)     | uniform [-0.05, 0.05]   |
| 1     | cart velocity x_dot     | uniform [-0.05, 0.05]   |
| 2     | pole angle theta (rad)  | uniform [-0.05, 0.05]   |
| 3     | pole angular velocity   | uniform [-0.05, 0.05]   |

Dynamics: Gymnasium's ``CartPole-v1`` (Euler integration) with a continuous
force ``F = force_mag * clip(a, -1, 1)``.  Failure: ``|x| > failure_position`` or
``|theta| > failure_angle``; reward -1 on the failing step, else 0.  On failure
the next state is a fresh start state (the caller resets; ``step`` does not).
Source: gymnasium/envs/classic_control/cartpole.py.
"""

import math
from typing import NamedTuple

from core.checks import non_negative, positive
from core.compiled import compiled
from core.envs.environment import Environment, TileVariable


class CartPoleParams(NamedTuple):
    gravity: float = 9.8
    masscart: float = 1.0
    masspole: float = 0.1
    length: float = 0.5  # half the pole's length, as Gymnasium names it
    tau: float = 0.02
    force_mag: float = 1.0  # the thesis' value; Gymnasium's is 10.0
    failure_position: float = 2.4
    failure_angle: float = 12 * 2 * math.pi / 360
    start_noise: float = 0.05


@compiled
def cartpole_step(state, action, p):
    """One Euler step of ``state``, in place (a trial allocates nothing per step); returns
    (reward, terminal, event): a failure is all three."""
    gravity, masscart, masspole, length = p.gravity, p.masscart, p.masspole, p.length
    tau, force_mag = p.tau, p.force_mag
    total_mass = masspole + masscart
    polemass_length = masspole * length
    force = force_mag * min(max(action, -1.0), 1.0)
    x, x_dot, theta, theta_dot = state[0], state[1], state[2], state[3]
    costheta = math.cos(theta)
    sintheta = math.sin(theta)
    temp = (force + polemass_length * (theta_dot * theta_dot) * sintheta) / total_mass
    thetaacc = (gravity * sintheta - costheta * temp) / (
        length * (4.0 / 3.0 - masspole * (costheta * costheta) / total_mass)
    )
    xacc = temp - polemass_length * thetaacc * costheta / total_mass
    x, theta = x + tau * x_dot, theta + tau * theta_dot
    state[0] = x
    state[1] = x_dot + tau * xacc
    state[2] = theta
    state[3] = theta_dot + tau * thetaacc
    # on locals: an array read in the short-circuit test would make numba count references
    limit_x, limit_theta = p.failure_position, p.failure_angle
    terminal = x < -limit_x or x > limit_x or theta < -limit_theta or theta > limit_theta
    return (-1.0 if terminal else 0.0), terminal, terminal


@compiled
def cartpole_reset(rng, p, state):
    """Write a start state into ``state``: every variable uniform in [-start_noise, start_noise] (4 draws)."""
    for i in range(4):
        state[i] = -p.start_noise + 2.0 * p.start_noise * rng.random()


ENVIRONMENT = Environment(
    name="cartpole",
    doc="balance a pole on a cart; failing (the cart off the track or the pole past 12 degrees) costs -1",
    constants=CartPoleParams,
    checks={
        "gravity": (non_negative, "gravity (m/s^2)"),
        "masscart": (positive, "mass of the cart (kg)"),
        "masspole": (positive, "mass of the pole (kg)"),
        "length": (positive, "half the pole's length (m)"),
        "tau": (positive, "seconds per step (Euler integration)"),
        "force_mag": (positive, "force of the action 1 (N); Gymnasium's is 10"),
        "failure_position": (positive, "|x| beyond which the cart has failed (m)"),
        "failure_angle": (positive, "|theta| beyond which the pole has failed (rad)"),
        "start_noise": (positive, "start states uniform in [-start_noise, start_noise] per variable"),
    },
    variables=(TileVariable("x", -4.8, 4.8, 10), TileVariable("x_dot", -4.0, 4.0, 20),
               TileVariable("theta", -0.419, 0.419, 10), TileVariable("theta_dot", -2.75, 2.75, 20)),
    offsets=10,
    step=cartpole_step,
    reset=cartpole_reset,
    events="failures (lower is better)",
    action="force = force_mag * clip(a, -1, 1) on the cart",
    type_split="push left or push right",
)
