"""The per-step loop of the three agents of design §3, compiled whole.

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

from core.compiled import compiled
from core.envs.cartpole import cartpole_reset, cartpole_step
from core.envs.mountaincar import mountaincar_reset, mountaincar_step
from core.policy import (
    actor_sigma,
    clipped_mean,
    log_policy_gradient,
    sample_action,
    sampling_variance,
)
from core.tiles import changed_positions, tile_cells, tile_indices_into
from core.traces import (
    COMMIT_EVERY,
    FEATURE,
    add_pending,
    commit_group,
    committed_values,
    move_to,
    moved_committed_values,
    refresh_overlaps,
    start_column,
    step_group,
    store_state,
)

CATV = 0
DOUBLE_AC = 1


@compiled
def open_uniform(rng):
    """A uniform in (0, 1): NumPy's [0, 1) double with 0 moved to 2^-54."""
    u = rng.random()
    return u if u > 0.0 else 2.0**-54


@compiled
def env_reset(env, rng, env_params, state):
    if env == 0:
        cartpole_reset(rng, env_params, state)
    else:
        mountaincar_reset(rng, env_params, state)


@compiled
def choose_greedy_type(values, n, epsilon, greedy_first, rng):
    """Epsilon-greedy over the type values values[:n], ties broken uniformly at random;
    with ``greedy_first`` the greedy type is always 0, as in the thesis' code."""
    if rng.random() < epsilon:
        return min(int(rng.random() * n), n - 1)
    if greedy_first:
        return 0
    best = values[0]
    for i in range(1, n):
        best = max(best, values[i])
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


@compiled
def softmax(prefs, first, out):
    """out = softmax(prefs[first:first + len(out)])."""
    n = out.shape[0]
    m = prefs[first]
    for d in range(1, n):
        m = max(m, prefs[first + d])
    total = 0.0
    for d in range(n):
        out[d] = math.exp(prefs[first + d] - m)
        total += out[d]
    for d in range(n):
        out[d] /= total


@compiled
def choose_softmax_type(probs, u):
    acc = 0.0
    for d in range(probs.shape[0] - 1):
        acc += probs[d]
        if u < acc:
            return d
    return probs.shape[0] - 1


@compiled
def run_agent(
    env, env_params, algorithm, n_types, truncated, reset_zero, variance_scaling,
    alphas, epsilon, greedy_first,
    low, high, width, tiles, offsets,
    ring_idx, ring_single, count, var_count, sizes, changed, old, ev_old, ev_new, ev_start, ev_n, ev_singles, ev_next,
    c_w, c_cw, c_cw2, c_ring_g, c_ring_c, c_overlap, c_pw, c_done,
    a_w, a_cw, a_cw2, a_ring_g, a_ring_c, a_overlap, a_pw, a_done,
    steps, curve_points, agent_rng, env_rng, record,
):
    """Run one trial; returns (total_return, events, curve).

    ``alphas`` = (alpha_theta, alpha_w, alpha_theta_hat, alpha_w_hat, alpha_r).
    ``record`` (float64[steps, 2], or 0 rows for none) receives each step's type and action.
    """
    alpha_theta, alpha_w, alpha_theta_hat, alpha_w_hat, alpha_r = (
        alphas[0], alphas[1], alphas[2], alphas[3], alphas[4],
    )
    n = n_types
    double = algorithm == DOUBLE_AC
    n_c = c_w.shape[1]
    n_a = a_w.shape[1]
    len_c = c_pw.shape[0]
    len_a = a_pw.shape[0]
    type_width = 2.0 / n

    v_now = np.zeros(n_c)  # critic values at s
    v_next = np.zeros(n_c)  # critic values at s'
    pref = np.zeros(n_a)  # actor preferences at s
    c_comm = np.zeros(n_c)  # committed parts of the values at the current state
    a_comm = np.zeros(n_a)
    c_comm_next = np.zeros(n_c)
    a_comm_next = np.zeros(n_a)
    probs = np.ones(n)
    sigma = np.empty(n)
    mu_c = np.empty(n)
    c_g = np.zeros(n_c)
    c_step = np.zeros(n_c)
    a_g = np.zeros(n_a)
    a_step = np.zeros(n_a)
    curve = np.zeros(curve_points)

    n_active = ring_idx.shape[1]
    idx = np.empty(n_active, dtype=FEATURE)  # the current state's active features
    cell = np.empty((low.shape[0], offsets), dtype=np.int64)  # and its cells (core.tiles)
    cell_next = np.empty_like(cell)
    moved = np.empty_like(cell)
    n_moved = np.empty(low.shape[0], dtype=np.int64)
    state = np.empty(low.shape[0])  # stepped in place
    env_reset(env, env_rng, env_params, state)
    tile_indices_into(state, low, high, width, tiles, offsets, idx, cell)
    store_state(ring_idx, ring_single, sizes, 0, idx)
    start_column(count, var_count, sizes, 0)
    refresh_overlaps(c_cw2, count, c_overlap)
    refresh_overlaps(a_cw2, count, a_overlap)
    committed_values(c_w, c_cw, sizes, idx, c_comm)
    committed_values(a_w, a_cw, sizes, idx, a_comm)
    r_bar = 0.0
    total = 0.0
    events = 0
    next_point = 0
    for t in range(steps):
        # values and preferences at s under the current weights
        for k in range(n_c):
            v_now[k] = c_comm[k]
        add_pending(c_ring_g, c_ring_c, c_overlap, c_done[0] + 1, t - 1, v_now)
        for k in range(n_a):
            pref[k] = a_comm[k]
        add_pending(a_ring_g, a_ring_c, a_overlap, a_done[0] + 1, t - 1, pref)
        if double:
            softmax(pref, 2 * n, probs)
            d = choose_softmax_type(probs, agent_rng.random()) if n > 1 else 0
        else:
            d = choose_greedy_type(v_now, n, epsilon, greedy_first, agent_rng) if n > 1 else 0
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

        # the dispatch here, not in a function: one that calls either kernel makes numba count
        # references to its arrays (core/compiled.py)
        if env == 0:
            reward, terminal = cartpole_step(state, action, env_params)
        else:
            reward, terminal = mountaincar_step(state, action, env_params)
        if terminal:
            events += 1
            env_reset(env, env_rng, env_params, state)
        tile_cells(state, low, high, width, tiles, offsets, cell_next)
        m = changed_positions(cell, cell_next, tiles, offsets, idx, changed, old, moved, n_moved)
        start, n_singles = move_to(ring_idx, ring_single, count, var_count, sizes, changed, old, ev_old, ev_new,
                                   ev_start, ev_n, ev_singles, ev_next, t, idx, m)
        refresh_overlaps(c_cw2, count, c_overlap)
        refresh_overlaps(a_cw2, count, a_overlap)
        if 2 * m > n_active:  # a reset: summing afresh is cheaper
            committed_values(c_w, c_cw, sizes, idx, c_comm_next)
            committed_values(a_w, a_cw, sizes, idx, a_comm_next)
        else:
            moved_committed_values(c_w, c_cw, ev_old, ev_new, start, n_singles, m, c_comm, c_comm_next)
            moved_committed_values(a_w, a_cw, ev_old, ev_new, start, n_singles, m, a_comm, a_comm_next)
        for k in range(n_c):
            v_next[k] = c_comm_next[k]
        add_pending(c_ring_g, c_ring_c, c_overlap, c_done[0] + 1, t - 1, v_next)
        if terminal and reset_zero:
            for k in range(n_c):
                v_next[k] = 0.0

        if double:
            target = v_next[d]
            delta_hat = reward - r_bar + v_next[n] - v_now[n]
        else:
            target = v_next[0]  # the greedy type's value at s'
            if not greedy_first:
                for i in range(1, n):
                    target = max(target, v_next[i])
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
        step_group(c_ring_g, c_ring_c, c_pw, t, c_g, c_step)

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
        step_group(a_ring_g, a_ring_c, a_pw, t, a_g, a_step)
        if (t + 1) % COMMIT_EVERY == 0:
            commit_group(c_w, c_cw, sizes, c_ring_g, c_ring_c, c_done, ring_idx,
                         ev_old, ev_new, ev_start, ev_n, ev_singles, t - len_c + 1)
            commit_group(a_w, a_cw, sizes, a_ring_g, a_ring_c, a_done, ring_idx,
                         ev_old, ev_new, ev_start, ev_n, ev_singles, t - len_a + 1)
            committed_values(c_w, c_cw, sizes, idx, c_comm_next)
            committed_values(a_w, a_cw, sizes, idx, a_comm_next)

        total += reward
        while next_point < curve_points and (next_point + 1) * steps // curve_points == t + 1:
            curve[next_point] = total / (t + 1)
            next_point += 1
        # copies, not swaps: a swap of two arrays costs numba four atomic reference counts
        cell[:, :] = cell_next
        c_comm[:] = c_comm_next
        a_comm[:] = a_comm_next
    return total, events, curve
