"""The thesis code's three agents and its framework's loop (design §13), compiled: ``thesis_ac``
(its single-level agent), ``thesis_catv`` (Algorithm 2 as the code runs it) and
``thesis_double_ac`` (Algorithm 1 as it runs it), on its own cart pole and mountain car. Every
departure of the code from the text is a switch (``Code.on``), True as the code does."""

import math
from typing import NamedTuple

import numpy as np

from core.compiled import compiled
from core.thesis_code.learners import act, low_level_step, value
from core.thesis_code.mt19937 import MAX_DRAW, draw, fraction
from core.thesis_code.tiles import active

AC, CATV, DOUBLE_AC = 0, 1, 2
CARTPOLE, MOUNTAINCAR = 0, 1


class Code(NamedTuple):
    """What an agent's loop reads besides its learners."""
    kind: int  # AC, CATV or DOUBLE_AC
    env: int  # CARTPOLE or MOUNTAINCAR
    fixed_start: bool  # mountain car: every reset at 0.6 (the code's unsigned division)
    scale: float  # the action sent is scale * a (ac on cart pole: 10)
    epsilon: float
    alpha_r: float
    average_reward: bool  # catv: the TD error less the average reward
    confine: bool  # catv: an untruncated sample clipped to its type's interval
    greedy_nan: bool  # catv: the greedy type is always backward
    stale: bool  # the unchosen critic neither decays nor steps, the unchosen actor relearns its last sample
    best_bootstrap: bool  # double_ac: V(s') the best type's
    eligibility_at_next: bool  # double_ac: the softmax's probabilities and eligibility at s'
    raw_low_reward: bool  # double_ac: the low level learns from the raw reward
    type_level_average: bool  # double_ac: the average reward moves with the type level's error
    terminal_zero: bool  # at a failure or goal V(s') is 0 (else the reset state's value)
    lam: float  # double_ac: the type actor's trace decay
    lam_w: float  # double_ac: the type critic's
    alpha_w_hat: float
    alpha_theta_hat: float


class TypeLevel(NamedTuple):
    """The double actor-critic's type level on binary features: a dense critic over the N
    features and a softmax actor over 2N (backward at x, forward at x + N), dense traces."""
    w: np.ndarray  # float64[N]
    theta: np.ndarray  # float64[2N]
    z_w: np.ndarray
    z_theta: np.ndarray
    x: np.ndarray  # int64[T]: the features of s


def type_level(n_features: int, n_tilings: int) -> TypeLevel:
    return TypeLevel(np.zeros(n_features), np.zeros(2 * n_features), np.zeros(n_features),
                     np.zeros(2 * n_features), np.zeros(n_tilings, dtype=np.int64))


@compiled
def _reset(env, fixed_start, rng, state):
    if env == CARTPOLE:
        for i in range(4):
            state[i] = fraction(rng) * 0.1 - 0.05
    else:
        f = float(draw(rng) // MAX_DRAW) if fixed_start else fraction(rng)
        state[0] = f * 0.2 + 0.6
        state[1] = 0.0


@compiled
def _step(env, state, action):
    """One step of the code's simulator with the action (clipped to [-1, 1]); failure or goal."""
    u = min(max(action, -1.0), 1.0)
    if env == CARTPOLE:
        dt = 0.02
        x, x_dot, theta, theta_dot = state[0], state[1], state[2], state[3]
        sin, cos = math.sin(theta), math.cos(theta)
        temp = (u + 0.05 * theta_dot * theta_dot * sin) / 1.1
        theta_acc = (9.8 * sin - cos * temp) / (0.5 * (4.0 / 3.0 - 0.1 * cos * cos / 1.1))
        x_acc = temp - 0.05 * theta_acc * cos / 1.1
        state[0], state[1], state[2], state[3] = x + dt * x_dot, x_dot + dt * x_acc, theta + dt * theta_dot, \
            theta_dot + dt * theta_acc
        return state[0] < -2.4 or state[0] > 2.4 or state[2] < -0.2095 or state[2] > 0.2095
    p, v = state[0], state[1]
    v += 1.0 * (u * 0.0015 - 0.0025 * math.cos(3 * (p - 1.2)))
    v = min(max(v, -0.07), 0.07)
    p = min(max(p + 1.0 * v, 0.0), 1.8)
    if p == 0 and v < 0:
        v = 0.0
    state[0], state[1] = p, v
    return p >= 1.65


@compiled
def _p_backward(tl, x):
    n = tl.w.shape[0]
    b = 0.0
    f = 0.0
    for i in range(x.shape[0]):
        b += tl.theta[x[i]]
    for i in range(x.shape[0]):
        f += tl.theta[x[i] + n]
    top = max(b, f)
    eb, ef = math.exp(b - top), math.exp(f - top)
    return eb / (eb + ef)


@compiled
def _choose(code, cr, tl, types, x, fw):
    """The next type: 0 forward, 1 backward."""
    if code.kind == AC:
        return 0
    if code.kind == DOUBLE_AC:
        return 1 if fraction(types) < _p_backward(tl, x) else 0
    if code.epsilon > 0 and fraction(types) < code.epsilon:
        return 0 if fraction(types) < 0.5 else 1
    if code.greedy_nan:
        return 1
    t = x.shape[0]
    return 0 if value(cr.tr, 0, x, t, fw) > value(cr.tr, 1, x, t, fw) else 1


@compiled
def _act(code, ac, chosen, rng, x, fw):
    a = act(ac, chosen, rng, x, fw)
    if code.confine:
        a = min(max(a, ac.bounds[chosen, 0]), ac.bounds[chosen, 1])
    return code.scale * a


@compiled
def _type_level_step(code, tl, chosen, x, reward, r_bar, terminal):
    """The double actor-critic's type level: its TD error, traces and steps (as the code)."""
    n = tl.w.shape[0]
    at = x if code.eligibility_at_next else tl.x
    p_b = _p_backward(tl, at)
    delta_hat = reward - r_bar
    z_theta, z_w = tl.z_theta, tl.z_w
    z_theta *= code.lam
    z_w *= code.lam_w
    for i in range(tl.x.shape[0]):
        delta_hat -= tl.w[tl.x[i]]
        tl.z_w[tl.x[i]] += 1.0
    if not terminal:
        ahead = 0.0
        for i in range(x.shape[0]):
            ahead += tl.w[x[i]]
        delta_hat += ahead
    backward = 1.0 if chosen == 1 else 0.0
    for i in range(at.shape[0]):
        tl.z_theta[at[i]] += backward - p_b
        tl.z_theta[at[i] + n] += (1.0 - backward) - (1.0 - p_b)
    c_w = code.alpha_w_hat * delta_hat
    for j in range(n):
        tl.w[j] += c_w * tl.z_w[j]
    c_theta = code.alpha_theta_hat * delta_hat
    for j in range(2 * n):
        tl.theta[j] += c_theta * tl.z_theta[j]
    return delta_hat


@compiled
def run_code(code, tiles, cr, ac, tl, steps, curve_points, agent_rng, init_rng, types, record):
    """The code's framework: the simulator reset twice, then at a failure or goal reset *before*
    the agent's update, which sees the new state with terminal set. (total, events, curve);
    ``record`` (steps x 2, or empty) gets each step's type and action."""
    fw = tiles.weights
    state = np.zeros(4 if code.env == CARTPOLE else 2)
    x = np.zeros(tiles.base.shape[0], dtype=np.int64)
    _reset(code.env, code.fixed_start, init_rng, state)
    _reset(code.env, code.fixed_start, init_rng, state)
    active(tiles, state, x)
    for k in range(cr.x.shape[0]):
        cr.x[k, :] = x
    tl.x[:] = x
    chosen = _choose(code, cr, tl, types, x, fw)
    action = _act(code, ac, chosen, agent_rng, x, fw)
    total = 0.0
    events = 0
    r_bar = 0.0
    curve = np.zeros(curve_points)
    point = 0
    keep = record.shape[0] > 0
    for t in range(steps):
        if keep:
            record[t, 0] = chosen
            record[t, 1] = action
        terminal = _step(code.env, state, action)
        if code.env == CARTPOLE:
            reward = -1.0 if terminal else 0.0
        else:
            reward = 0.0 if terminal else -1.0
        total += reward
        if terminal:
            _reset(code.env, code.fixed_start, init_rng, state)
            events += 1
        active(tiles, state, x)
        zero = terminal and code.terminal_zero  # what learning sees of the transition
        if code.kind == DOUBLE_AC:
            delta_hat = _type_level_step(code, tl, chosen, x, reward, r_bar, zero)
            low = reward if code.raw_low_reward else reward - r_bar
            delta = low_level_step(cr, ac, chosen, x, low, zero, code.stale, code.best_bootstrap, fw)
            r_bar += code.alpha_r * (delta_hat if code.type_level_average else delta)
            tl.x[:] = x
        else:
            r = reward - r_bar if code.average_reward else reward
            delta = low_level_step(cr, ac, chosen, x, r, zero, code.stale, code.best_bootstrap, fw)
            if code.average_reward:
                r_bar += code.alpha_r * delta
        chosen = _choose(code, cr, tl, types, x, fw)
        action = _act(code, ac, chosen, agent_rng, x, fw)
        while point < curve_points and (point + 1) * steps // curve_points == t + 1:  # as core's curve
            curve[point] = total / (t + 1)
            point += 1
    return total, events, curve
