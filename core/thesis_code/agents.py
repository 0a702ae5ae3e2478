"""The thesis code's three agents and its framework's loop (design §13), compiled: ``thesis_ac``
(its single-level agent), ``thesis_catv`` (Algorithm 2 as the code runs it) and
``thesis_double_ac`` (Algorithm 1 as it runs it), on its own cart pole and mountain car. Every
departure of the code from the text is a switch (``Code.on``), True as the code does."""

import math
from typing import NamedTuple

import numpy as np

from core.compiled import compiled, inlined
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
    angle_limit: float  # cart pole: it fails past this angle (rad)
    goal_at_any_speed: bool  # mountain car: the goal is reached whatever the speed
    scale: float  # the action sent is scale * a (ac on cart pole: 10)
    epsilon: float
    alpha_r: float
    average_reward: bool  # catv: the TD error less the average reward
    confine: bool  # catv: an untruncated sample clipped to its type's interval
    greedy_nan: bool  # catv: the greedy type is always backward
    ties_backward: bool  # catv: a tie of the type values is backward (else a coin of the type stream)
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
    """The double actor-critic's type level on binary features: a critic over the N features and
    a softmax actor over 2N (backward at x, forward at x + N), with the code's dense traces. A
    trace entry is nonzero only once its feature has been seen, so the decays and steps run over
    the entries that are (``live``), which changes no bit of the dense arithmetic."""
    w: np.ndarray  # float64[N]
    theta: np.ndarray  # float64[2N]
    z_w: np.ndarray
    z_theta: np.ndarray
    x: np.ndarray  # int64[1, T]: the features of s
    live_w: np.ndarray  # int64[N]: the nonzero entries of z_w, in no order
    live_theta: np.ndarray  # int64[2N]
    held: np.ndarray  # bool[3N]: whether an entry is listed (z_w's, then z_theta's)
    n_live: np.ndarray  # int64[2]


def type_level(n_features: int, n_tilings: int) -> TypeLevel:
    return TypeLevel(np.zeros(n_features), np.zeros(2 * n_features), np.zeros(n_features),
                     np.zeros(2 * n_features), np.zeros((1, n_tilings), dtype=np.int64),
                     np.zeros(n_features, dtype=np.int64), np.zeros(2 * n_features, dtype=np.int64),
                     np.zeros(3 * n_features, dtype=np.bool_), np.zeros(2, dtype=np.int64))


@inlined
def _decay_live(z, live, which, held, offset, n_live, decay):
    """z *= decay on the listed entries; those that reach 0 leave the list."""
    kept = 0
    for j in range(n_live[which]):
        f = live[j]
        z[f] *= decay
        if z[f] != 0.0:
            live[kept] = f
            kept += 1
        else:
            held[offset + f] = False
    n_live[which] = kept


@inlined
def _add_live(z, live, which, held, offset, n_live, f, amount):
    z[f] += amount
    if not held[offset + f]:
        held[offset + f] = True
        live[n_live[which]] = f
        n_live[which] += 1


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
def _step(code, state, action):
    """One step of the code's simulator with the action (clipped to [-1, 1]); failure or goal."""
    u = min(max(action, -1.0), 1.0)
    if code.env == CARTPOLE:
        dt = 0.02
        x, x_dot, theta, theta_dot = state[0], state[1], state[2], state[3]
        sin, cos = math.sin(theta), math.cos(theta)
        temp = (u + 0.05 * theta_dot * theta_dot * sin) / 1.1
        theta_acc = (9.8 * sin - cos * temp) / (0.5 * (4.0 / 3.0 - 0.1 * cos * cos / 1.1))
        x_acc = temp - 0.05 * theta_acc * cos / 1.1
        state[0], state[1], state[2], state[3] = x + dt * x_dot, x_dot + dt * x_acc, theta + dt * theta_dot, \
            theta_dot + dt * theta_acc
        ended = state[0] < -2.4 or state[0] > 2.4 or state[2] < -code.angle_limit or state[2] > code.angle_limit
    else:
        p, v = state[0], state[1]
        v += 1.0 * (u * 0.0015 - 0.0025 * math.cos(3 * (p - 1.2)))
        v = min(max(v, -0.07), 0.07)
        p = min(max(p + 1.0 * v, 0.0), 1.8)
        if p == 0 and v < 0:
            v = 0.0
        state[0], state[1] = p, v
        ended = p >= 1.65 and (v >= 0 or not code.goal_at_any_speed)
    return ended


@inlined
def _p_backward(tl, xs, t):
    """The softmax's probability of backward at the first t features in row 0 of ``xs``."""
    theta = tl.theta
    n = tl.w.shape[0]
    b = 0.0
    f = 0.0
    for i in range(t):
        b += theta[xs[0, i]]
    for i in range(t):
        f += theta[xs[0, i] + n]
    top = max(b, f)
    eb, ef = math.exp(b - top), math.exp(f - top)
    return eb / (eb + ef)


@compiled
def _choose(code, cr, tl, types, xs, fw):
    """The next type: 0 forward, 1 backward. (Learners are read outside branches, whose
    reach is in the counts of features read: core/compiled.py.)"""
    tr = cr.tr
    t = xs.shape[1]
    dac, catv = code.kind == DOUBLE_AC, code.kind == CATV
    p_b = _p_backward(tl, xs, t if dac else 0)
    u_type = fraction(types) if dac else 1.0
    explore = catv and code.epsilon > 0 and fraction(types) < code.epsilon
    forward_at_random = fraction(types) < 0.5 if explore else False
    compare = catv and not explore and not code.greedy_nan
    v_forward = value(tr, 0, xs, 0, t if compare else 0, fw)
    v_backward = value(tr, 1, xs, 0, t if compare else 0, fw)
    coin = compare and v_forward == v_backward and not code.ties_backward
    forward_on_tie = fraction(types) < 0.5 if coin else False
    greedy = 0 if (forward_on_tie if coin else compare and v_forward > v_backward) else 1
    catv_type = (0 if forward_at_random else 1) if explore else greedy
    return (1 if u_type < p_b else 0) if dac else (catv_type if catv else 0)


@compiled
def _act(code, ac, chosen, rng, xs, fw):
    lo, hi = ac.bounds[chosen, 0], ac.bounds[chosen, 1]
    a = act(ac, chosen, rng, xs, 0, fw)
    return code.scale * (min(max(a, lo), hi) if code.confine else a)


@compiled
def _type_level_step(code, tl, chosen, xs, reward, r_bar, terminal):
    """The double actor-critic's type level: its TD error, traces and steps (as the code), s'
    the features in row 0 of ``xs``."""
    n = tl.w.shape[0]
    t = xs.shape[1]
    w, theta, z_w, z_theta, x_prev = tl.w, tl.theta, tl.z_w, tl.z_theta, tl.x
    live_w, live_theta, held, n_live = tl.live_w, tl.live_theta, tl.held, tl.n_live
    at_next = code.eligibility_at_next
    p_b = _p_backward(tl, xs if at_next else x_prev, t)
    delta_hat = reward - r_bar
    _decay_live(z_theta, live_theta, 1, held, n, n_live, code.lam)
    _decay_live(z_w, live_w, 0, held, 0, n_live, code.lam_w)
    for i in range(t):
        delta_hat -= w[x_prev[0, i]]
        _add_live(z_w, live_w, 0, held, 0, n_live, x_prev[0, i], 1.0)
    ahead = 0.0
    for i in range(0 if terminal else t):
        ahead += w[xs[0, i]]
    delta_hat += ahead
    backward = 1.0 if chosen == 1 else 0.0
    for i in range(t):
        f = xs[0, i] if at_next else x_prev[0, i]
        _add_live(z_theta, live_theta, 1, held, n, n_live, f, backward - p_b)
        _add_live(z_theta, live_theta, 1, held, n, n_live, f + n, (1.0 - backward) - (1.0 - p_b))
    c_w = code.alpha_w_hat * delta_hat
    for j in range(n_live[0]):
        f = live_w[j]
        w[f] += c_w * z_w[f]
    c_theta = code.alpha_theta_hat * delta_hat
    for j in range(n_live[1]):
        f = live_theta[j]
        theta[f] += c_theta * z_theta[f]
    return delta_hat


@compiled
def run_code(code, tiles, cr, ac, tl, steps, curve_points, agent_rng, init_rng, types, record):
    """The code's framework: the simulator reset twice, then at a failure or goal reset *before*
    the agent's update, which sees the new state with terminal set. (total, events, curve);
    ``record`` (steps x 2, or empty) gets each step's type and action."""
    fw = tiles.weights
    state = np.zeros(4 if code.env == CARTPOLE else 2)
    t_count = tiles.base.shape[0]
    x = np.zeros((1, t_count), dtype=np.int64)  # the current features, as the learners read them (row 0)
    _reset(code.env, code.fixed_start, init_rng, state)
    _reset(code.env, code.fixed_start, init_rng, state)
    active(tiles, state, x)
    for k in range(cr.x.shape[0]):
        for i in range(t_count):
            cr.x[k, i] = x[0, i]
    tl_x = tl.x
    for i in range(t_count):
        tl_x[0, i] = x[0, i]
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
        terminal = _step(code, state, action)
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
            for i in range(t_count):
                tl_x[0, i] = x[0, i]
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
