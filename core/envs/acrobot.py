"""The acrobot, a two-link arm driven at its elbow, as a continuing problem (design §1).

| index | state                              | start / reset        |
|-------|------------------------------------|----------------------|
| 0     | theta1, the first link's angle     | uniform [-0.1, 0.1]  |
| 1     | theta2, the second link's, relative | uniform [-0.1, 0.1] |
| 2     | theta1_dot (bounded by 4 pi)       | uniform [-0.1, 0.1]  |
| 3     | theta2_dot (bounded by 9 pi)       | uniform [-0.1, 0.1]  |

Dynamics: Gymnasium's ``Acrobot-v1`` ("book" equations, one fourth-order Runge-Kutta step
over ``dt``, angles wrapped into [-pi, pi], velocities bounded), with a continuous torque
``tau = torque_mag * clip(a, -1, 1)`` in place of Gymnasium's three.  Goal: the tip above
the line, ``-cos(theta1) - cos(theta1 + theta2) > 1`` after the step; reward -1 every
step, 0 on the step that reaches it (then the caller resets).
Source: gymnasium/envs/classic_control/acrobot.py.
"""

import math
from typing import NamedTuple

from core.checks import non_negative, positive
from core.compiled import compiled, inlined
from core.envs.environment import Environment, TileVariable


class AcrobotParams(NamedTuple):
    link_length_1: float = 1.0
    link_mass_1: float = 1.0
    link_mass_2: float = 1.0
    link_com_1: float = 0.5
    link_com_2: float = 0.5
    link_moi: float = 1.0
    gravity: float = 9.8
    dt: float = 0.2
    max_vel_1: float = 4 * math.pi
    max_vel_2: float = 9 * math.pi
    torque_mag: float = 1.0
    start_noise: float = 0.1


@inlined
def derivatives(p, tau, theta1, theta2, dtheta1, dtheta2):
    """d/dt of the state: Gymnasium's ``_dsdt``, "book" variant, term for term."""
    m1, m2, l1, lc1, lc2 = p.link_mass_1, p.link_mass_2, p.link_length_1, p.link_com_1, p.link_com_2
    i1 = i2 = p.link_moi
    g = p.gravity
    d1 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * math.cos(theta2)) + i1 + i2
    d2 = m2 * (lc2**2 + l1 * lc2 * math.cos(theta2)) + i2
    phi2 = m2 * lc2 * g * math.cos(theta1 + theta2 - math.pi / 2.0)
    phi1 = (
        -m2 * l1 * lc2 * dtheta2**2 * math.sin(theta2)
        - 2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * math.sin(theta2)
        + (m1 * lc1 + m2 * l1) * g * math.cos(theta1 - math.pi / 2)
        + phi2
    )
    ddtheta2 = (tau + d2 / d1 * phi1 - m2 * l1 * lc2 * dtheta1**2 * math.sin(theta2) - phi2) / (
        m2 * lc2**2 + i2 - d2**2 / d1)
    ddtheta1 = -(d2 * ddtheta2 + phi1) / d1
    return dtheta1, dtheta2, ddtheta1, ddtheta2


@inlined
def wrap(x, low, high):
    diff = high - low
    while x > high:
        x = x - diff
    while x < low:
        x = x + diff
    return x


@compiled
def acrobot_step(state, action, p):
    """One Runge-Kutta step of ``state``, in place; returns (reward, terminal, event):
    reaching the goal is all three."""
    tau = p.torque_mag * min(max(action, -1.0), 1.0)
    dt = p.dt
    dt2 = dt / 2.0
    y0, y1, y2, y3 = state[0], state[1], state[2], state[3]
    a0, a1, a2, a3 = derivatives(p, tau, y0, y1, y2, y3)
    b0, b1, b2, b3 = derivatives(p, tau, y0 + dt2 * a0, y1 + dt2 * a1, y2 + dt2 * a2, y3 + dt2 * a3)
    c0, c1, c2, c3 = derivatives(p, tau, y0 + dt2 * b0, y1 + dt2 * b1, y2 + dt2 * b2, y3 + dt2 * b3)
    e0, e1, e2, e3 = derivatives(p, tau, y0 + dt * c0, y1 + dt * c1, y2 + dt * c2, y3 + dt * c3)
    theta1 = wrap(y0 + dt / 6.0 * (a0 + 2 * b0 + 2 * c0 + e0), -math.pi, math.pi)
    theta2 = wrap(y1 + dt / 6.0 * (a1 + 2 * b1 + 2 * c1 + e1), -math.pi, math.pi)
    dtheta1 = min(max(y2 + dt / 6.0 * (a2 + 2 * b2 + 2 * c2 + e2), -p.max_vel_1), p.max_vel_1)
    dtheta2 = min(max(y3 + dt / 6.0 * (a3 + 2 * b3 + 2 * c3 + e3), -p.max_vel_2), p.max_vel_2)
    state[0] = theta1
    state[1] = theta2
    state[2] = dtheta1
    state[3] = dtheta2
    terminal = -math.cos(theta1) - math.cos(theta2 + theta1) > 1.0
    return (0.0 if terminal else -1.0), terminal, terminal


@compiled
def acrobot_reset(rng, p, state):
    """Write a start state into ``state``: every variable uniform in [-start_noise, start_noise] (4 draws)."""
    for i in range(4):
        state[i] = -p.start_noise + 2.0 * p.start_noise * rng.random()


ENVIRONMENT = Environment(
    name="acrobot",
    doc="swing the tip of a two-link arm above a line by a torque at its elbow; -1 every step until then",
    constants=AcrobotParams,
    checks={
        "link_length_1": (positive, "length of the first link (m)"),
        "link_mass_1": (positive, "mass of the first link (kg)"),
        "link_mass_2": (positive, "mass of the second link (kg)"),
        "link_com_1": (positive, "the first link's centre of mass from its joint (m)"),
        "link_com_2": (positive, "the second link's centre of mass from its joint (m)"),
        "link_moi": (positive, "moment of inertia of either link"),
        "gravity": (non_negative, "gravity (m/s^2)"),
        "dt": (positive, "seconds per step (one Runge-Kutta step)"),
        "max_vel_1": (positive, "|theta1_dot| is bounded by this (rad/s)"),
        "max_vel_2": (positive, "|theta2_dot| is bounded by this (rad/s)"),
        "torque_mag": (positive, "torque of the action 1 at the elbow; Gymnasium's torques are -1, 0, 1"),
        "start_noise": (positive, "start states uniform in [-start_noise, start_noise] per variable"),
    },
    variables=(TileVariable("theta1", -math.pi, math.pi, 10), TileVariable("theta2", -math.pi, math.pi, 10),
               TileVariable("theta1_dot", -4 * math.pi, 4 * math.pi, 10),
               TileVariable("theta2_dot", -9 * math.pi, 9 * math.pi, 10)),
    offsets=10,
    step=acrobot_step,
    reset=acrobot_reset,
    events="goals reached (higher is better)",
    action="torque at the elbow = torque_mag * clip(a, -1, 1)",
    type_split="torque one way or the other",
)
