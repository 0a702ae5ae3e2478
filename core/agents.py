"""The per-step loop of the three agents of SPEC §3, compiled whole.

``ac`` is ``catv`` with one action type (no type choice, no random draws for it).
Learners live in two trace groups (``core.traces``):

- the critic group (decay ``lambda_w``): critic ``i`` of type ``i`` at index ``i``;
  ``double_ac``'s type-level critic ``w_hat`` at index ``n``;
- the actor group (decay ``lambda_theta``): type ``i``'s mean weights at ``2i`` and
  spread weights at ``2i + 1``; ``double_ac``'s softmax row ``d`` at ``2n + d``.

Random draws, in order, each step (agent stream): the type choice (``catv``: one
uniform for the epsilon test, a second for an exploratory type or a tie among
greedy types; ``double_ac``: one uniform by the inverse CDF of the softmax;
none with one type), then one uniform for the action.  The environment stream
draws only for start states.
"""

import math

import numpy as np
from numba import njit

from core.envs.cartpole import cartpole_reset, cartpole_step
from core.envs.mountaincar import mountaincar_reset, mountaincar_step
from core.policy import (
    actor_sigma,
    clipped_mean,
    log_policy_gradient,
    sample_action,
    sampling_variance,
)
from core.tiles import tile_indices
from core.traces import group_step, group_values

CATV = 0
DOUBLE_AC = 1


@njit(cache=True)
def open_uniform(rng):
    """A uniform in (0, 1): NumPy's [0, 1) double with 0 moved to 2^-54."""
    u = rng.random()
    return u if u > 0.0 else 2.0**-54


@njit(cache=True)
def env_step(env, state, action, env_params):
    if env == 0:
        return cartpole_step(state, action, env_params)
    return mountaincar_step(state, action, env_params)


@njit(cache=True)
def env_reset(env, rng, env_params):
    if env == 0:
        return cartpole_reset(rng, env_params)
    return mountaincar_reset(rng, env_params)


@njit(cache=True)
def choose_greedy_type(values, epsilon, rng):
    """Epsilon-greedy over the type values, ties broken uniformly at random."""
    n = values.shape[0]
    if rng.random() < epsilon:
        return min(int(rng.random() * n), n - 1)
    best = values.max()
    ties = 0
    for i in range(n):
        if values[i] == best:
            ties += 1
    pick = 0
    if ties > 1:
        pick = min(int(rng.random() * ties), ties - 1)
    for i in range(n):
        if values[i] == best:
            if pick == 0:
                return i
            pick -= 1
    return n - 1


@njit(cache=True)
def softmax(prefs, out):
    m = prefs.max()
    total = 0.0
    for d in range(prefs.shape[0]):
        out[d] = math.exp(prefs[d] - m)
        total += out[d]
    for d in range(prefs.shape[0]):
        out[d] /= total


@njit(cache=True)
def choose_softmax_type(probs, u):
    acc = 0.0
    for d in range(probs.shape[0] - 1):
        acc += probs[d]
        if u < acc:
            return d
    return probs.shape[0] - 1


@njit(cache=True)
def run_agent(
    env, env_params, algorithm, n_types, truncated, reset_zero, variance_scaling,
    alphas, epsilon,
    low, high, width, tiles, offsets,
    c_wyp, c_fwk, c_ring_idx, c_ring_g, c_ring_b, c_ring_a, c_s, c_meta, c_pw, c_ipw,
    a_wyp, a_fwk, a_ring_idx, a_ring_g, a_ring_b, a_ring_a, a_s, a_meta, a_pw, a_ipw,
    steps, curve_points, agent_rng, env_rng, record,
):
    """Run one trial; returns (total_return, events, curve).

    ``record`` (float64[steps, 2], or 0 rows for none) receives each step's type and action.

    ``alphas`` = (alpha_theta, alpha_w, alpha_theta_hat, alpha_w_hat, alpha_r).
    """
    alpha_theta, alpha_w, alpha_theta_hat, alpha_w_hat, alpha_r = (
        alphas[0], alphas[1], alphas[2], alphas[3], alphas[4],
    )
    n = n_types
    double = algorithm == DOUBLE_AC
    n_active = c_fwk.shape[1]
    n_c = c_wyp.shape[1]
    n_a = a_wyp.shape[1]
    type_width = 2.0 / n

    idx = np.empty(n_active, dtype=np.int32)
    idx_next = np.empty(n_active, dtype=np.int32)
    v_now = np.zeros(n_c)
    v_next = np.zeros(n_c)
    pref = np.zeros(n_a)
    probs = np.ones(n)
    sigma = np.empty(n)
    mu_c = np.empty(n)
    c_g = np.zeros(n_c)
    c_step = np.zeros(n_c)
    a_g = np.zeros(n_a)
    a_step = np.zeros(n_a)
    curve = np.zeros(curve_points)

    state = env_reset(env, env_rng, env_params)
    tile_indices(state, low, high, width, tiles, offsets, idx)
    r_bar = 0.0
    total = 0.0
    events = 0
    next_point = 0
    for t in range(steps):
        # values and preferences at s under the current weights
        group_values(c_wyp, c_s, c_fwk, idx, v_now)
        group_values(a_wyp, a_s, a_fwk, idx, pref)
        if double:
            softmax(pref[2 * n:], probs)
            d = choose_softmax_type(probs, agent_rng.random()) if n > 1 else 0
        else:
            d = choose_greedy_type(v_now[:n], epsilon, agent_rng) if n > 1 else 0
        for i in range(n):
            lo = -1.0 + i * type_width
            sigma[i] = actor_sigma(pref[2 * i + 1], type_width)
            mu_c[i] = clipped_mean(pref[2 * i], sigma[i], lo, lo + type_width)
        lo = -1.0 + d * type_width
        hi = lo + type_width
        a, action = sample_action(mu_c[d], sigma[d], lo, hi, truncated, open_uniform(agent_rng))

        if record.shape[0] > 0:
            record[t, 0] = d
            record[t, 1] = action
        nxt, reward, terminal = env_step(env, state, action, env_params)
        if terminal:
            events += 1
            nxt = env_reset(env, env_rng, env_params)
        tile_indices(nxt, low, high, width, tiles, offsets, idx_next)
        group_values(c_wyp, c_s, c_fwk, idx_next, v_next)
        if terminal and reset_zero:
            v_next[:] = 0.0

        if double:
            target = v_next[d]
            delta_hat = reward - r_bar + v_next[n] - v_now[n]
        else:
            target = v_next[:n].max()
            delta_hat = 0.0
        delta = reward - r_bar + target - v_now[d]
        r_bar += alpha_r * delta

        for k in range(n_c):
            c_g[k] = 0.0
            c_step[k] = alpha_w * delta
        c_g[d] = 1.0
        if double:
            c_g[n] = 1.0
            c_step[n] = alpha_w_hat * delta_hat
        group_step(c_wyp, c_fwk, c_ring_idx, c_ring_g, c_ring_b, c_ring_a, c_s, c_meta,
                   c_pw, c_ipw, t, idx, c_g, c_step)

        for k in range(n_a):
            a_g[k] = 0.0
        for i in range(n):
            lo_i = -1.0 + i * type_width
            scale = alpha_theta
            if variance_scaling:
                scale *= sampling_variance(mu_c[i], sigma[i], lo_i, lo_i + type_width, truncated)
            a_step[2 * i] = scale * delta
            a_step[2 * i + 1] = scale * delta
        g_mu, g_s = log_policy_gradient(a, mu_c[d], sigma[d], lo, hi, type_width, truncated)
        a_g[2 * d] = g_mu
        a_g[2 * d + 1] = g_s
        if double:
            for e in range(n):
                a_g[2 * n + e] = (1.0 if e == d else 0.0) - probs[e]
                a_step[2 * n + e] = alpha_theta_hat * delta_hat
        group_step(a_wyp, a_fwk, a_ring_idx, a_ring_g, a_ring_b, a_ring_a, a_s, a_meta,
                   a_pw, a_ipw, t, idx, a_g, a_step)

        total += reward
        while next_point < curve_points and (next_point + 1) * steps // curve_points == t + 1:
            curve[next_point] = total / (t + 1)
            next_point += 1
        state = nxt
        idx, idx_next = idx_next, idx
    return total, events, curve
