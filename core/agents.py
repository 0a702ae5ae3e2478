"""The per-step loop of the three agents of design §3, compiled whole, once per environment.

``ac`` is ``catv`` with one action type (no type choice, no random draws for it).
Learners live in two trace groups (``core.traces``):

- the critic group (decay ``lambda_w``): critic ``i`` of type ``i`` at index ``i``;
  ``double_ac``'s type-level critic ``w_hat`` at index ``n`` (none with ``shared_critic``);
- the actor group (decay ``lambda_theta``): type ``i``'s mean weights at ``2i`` and
  spread weights at ``2i + 1``; ``double_ac``'s softmax row ``d`` at ``2n + d``.

Random draws, in order, each step (agent stream): the type choice (``catv``: one
uniform for the epsilon test, a second for an exploratory type or a tie among
greedy types; ``double_ac``: one uniform by the inverse CDF of the softmax;
none with one type), then one uniform for the action.  With ``type_target = "chosen"``
the type of the next step is chosen at the end of this one instead (the same draws, in
the same order).  The environment stream draws only for start states.

The environment comes in as its constants (``core.envs``): numba compiles ``run_agent``
for each environment's NamedTuple class, with that environment's step inlined.
"""

import math
from typing import NamedTuple

import numpy as np

from core.compiled import compiled, in_process
from core.envs.environment import env_observe, env_reset, env_step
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
    mark_moves,
    mark_state,
    move_to,
    moved_committed_values,
    refresh_overlaps,
    start_history,
    step_group,
)


class Agent(NamedTuple):
    """What the loop needs of an agent's resolved parameters (design §3)."""

    double: bool  # double_ac's softmax type level, else catv's epsilon-greedy choice (ac: one type)
    n_types: int
    truncated: bool
    reset_zero: bool  # V(s') = 0 at a terminal transition
    variance_scaling: bool  # the actor's step times its sampling variance
    alpha_theta: float
    alpha_w: float
    alpha_theta_hat: float
    alpha_w_hat: float
    alpha_r: float
    epsilon: float
    greedy_first: bool  # catv's greedy type is always the first (the thesis' code)
    chosen_target: bool  # catv bootstraps from the type chosen at s' (SARSA over types)
    shared_critic: bool  # double_ac's type level learns from the chosen type's critic


@compiled
def open_uniform(rng):
    """A uniform in (0, 1): NumPy's [0, 1) double with 0 moved to 2^-54."""
    u = rng.random()
    return u if u > 0.0 else 2.0**-54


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
def run_agent(agent, constants, coder, history, critics, actors, written, steps, curve_points, agent_rng, env_rng,
              record):
    """Run one trial; returns (total_return, events, curve).

    ``agent`` (Agent), ``constants`` (the environment's), ``coder`` (core.tiles.TileCoder),
    ``history``, ``critics``, ``actors`` and ``written`` (core.traces: it gets the rows of
    the weights the trial may write); ``record`` (float64[steps, 2], or 0 rows for none)
    receives each step's type and action.
    """
    n = agent.n_types
    double = agent.double
    own_type_critic = double and not agent.shared_critic
    n_c = critics.w.shape[1]
    n_a = actors.w.shape[1]
    type_width = 2.0 / n
    sizes = history.sizes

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

    # the tile coder's arrays as locals: read from the tuple inside the loop, each would be a
    # new reference, counted (core/compiled.py)
    low, high, width, tiles, offsets = coder.low, coder.high, coder.width, coder.tiles, coder.offsets
    changed, old = history.changed, history.old
    n_vars = low.shape[0]
    n_active = history.ring_idx.shape[1]
    idx = np.empty(n_active, dtype=FEATURE)  # the current state's active features
    cell = np.empty((n_vars, coder.offsets), dtype=np.int64)  # and its cells (core.tiles)
    cell_next = np.empty_like(cell)
    moved = np.empty_like(cell)
    n_moved = np.empty(n_vars, dtype=np.int64)
    state = np.empty(n_vars)  # stepped in place
    observed = np.empty(n_vars)  # the tiled variables, where the environment does not tile its state
    env_reset(constants, env_rng, state)
    tile_indices_into(env_observe(constants, state, observed), coder.low, coder.high, coder.width, coder.tiles,
                      coder.offsets, idx, cell)
    start_history(history, idx)
    mark_state(idx, written)
    refresh_overlaps(critics, history)
    refresh_overlaps(actors, history)
    committed_values(critics, sizes, idx, c_comm)
    committed_values(actors, sizes, idx, a_comm)
    r_bar = 0.0
    total = 0.0
    events = 0
    next_point = 0
    d_next = 0
    for t in range(steps):
        # values and preferences at s under the current weights
        for k in range(n_c):
            v_now[k] = c_comm[k]
        add_pending(critics, t - 1, v_now)
        for k in range(n_a):
            pref[k] = a_comm[k]
        add_pending(actors, t - 1, pref)
        if n == 1:
            d = 0
        elif double:
            softmax(pref, 2 * n, probs)
            d = choose_softmax_type(probs, agent_rng.random())
        elif agent.chosen_target and t > 0:
            d = d_next  # chosen at the end of the last step
        else:
            d = choose_greedy_type(v_now, n, agent.epsilon, agent.greedy_first, agent_rng)
        for i in range(n):
            lo = -1.0 + i * type_width
            sigma[i] = actor_sigma(pref[2 * i + 1], type_width)
            mu_c[i] = clipped_mean(pref[2 * i], sigma[i], lo, lo + type_width)
        lo = -1.0 + d * type_width
        hi = lo + type_width
        a, action = sample_action(mu_c[d], sigma[d], lo, hi, agent.truncated, open_uniform(agent_rng))
        if record.shape[0] > 0:
            record[t, 0] = d
            record[t, 1] = action

        reward, terminal, event = env_step(constants, state, action)
        if event:
            events += 1
        if terminal:
            env_reset(constants, env_rng, state)
        tile_cells(env_observe(constants, state, observed), low, high, width, tiles, offsets, cell_next)
        m = changed_positions(cell, cell_next, tiles, offsets, idx, changed, old, moved, n_moved)
        start, n_singles = move_to(history, t, idx, m)
        refresh_overlaps(critics, history)
        refresh_overlaps(actors, history)
        if 2 * m > n_active:  # a reset: summing afresh is cheaper
            committed_values(critics, sizes, idx, c_comm_next)
            committed_values(actors, sizes, idx, a_comm_next)
        else:
            moved_committed_values(critics, history, start, n_singles, m, c_comm, c_comm_next)
            moved_committed_values(actors, history, start, n_singles, m, a_comm, a_comm_next)
        for k in range(n_c):
            v_next[k] = c_comm_next[k]
        add_pending(critics, t - 1, v_next)
        if agent.chosen_target and not double and n > 1:  # the next type, by the values before this update
            d_next = choose_greedy_type(v_next, n, agent.epsilon, agent.greedy_first, agent_rng)
        if terminal and agent.reset_zero:
            for k in range(n_c):
                v_next[k] = 0.0

        # the TD errors (design §3)
        delta_hat = 0.0
        if double:
            target = v_next[d]
            if own_type_critic:
                delta_hat = reward - r_bar + v_next[n] - v_now[n]
        elif agent.chosen_target:
            target = v_next[d_next]
        else:
            target = v_next[0]  # the greedy type's value at s'
            if not agent.greedy_first:
                for i in range(1, n):
                    target = max(target, v_next[i])
        delta = reward - r_bar + target - v_now[d]
        if double and not own_type_critic:
            delta_hat = delta
        r_bar += agent.alpha_r * delta

        # the critics: every type's trace decays, the chosen type adds x(s)
        for k in range(n_c):
            c_g[k] = 0.0
            c_step[k] = agent.alpha_w * delta
        c_g[d] = 1.0
        if own_type_critic:
            c_g[n] = 1.0
            c_step[n] = agent.alpha_w_hat * delta_hat
        step_group(critics, t, c_g, c_step)

        # the actors: the chosen type's log-policy gradient; every type steps along its trace
        for k in range(n_a):
            a_g[k] = 0.0
        for i in range(n):
            lo_i = -1.0 + i * type_width
            scale = agent.alpha_theta
            if agent.variance_scaling:
                scale *= sampling_variance(mu_c[i], sigma[i], lo_i, lo_i + type_width, agent.truncated)
            a_step[2 * i] = scale * delta
            a_step[2 * i + 1] = scale * delta
        g_mu, g_s = log_policy_gradient(a, mu_c[d], sigma[d], lo, hi, type_width, agent.truncated)
        a_g[2 * d] = g_mu
        a_g[2 * d + 1] = g_s
        if double:
            for e in range(n):
                a_g[2 * n + e] = (1.0 if e == d else 0.0) - probs[e]
                a_step[2 * n + e] = agent.alpha_theta_hat * delta_hat
        step_group(actors, t, a_g, a_step)
        if (t + 1) % COMMIT_EVERY == 0:
            mark_moves(history, t, written)
            commit_group(critics, history, t)
            commit_group(actors, history, t)
            committed_values(critics, sizes, idx, c_comm_next)
            committed_values(actors, sizes, idx, a_comm_next)

        total += reward
        while next_point < curve_points and (next_point + 1) * steps // curve_points == t + 1:
            curve[next_point] = total / (t + 1)
            next_point += 1
        # copies, not swaps: a swap of two arrays costs numba four atomic reference counts
        cell[:, :] = cell_next
        c_comm[:] = c_comm_next
        a_comm[:] = a_comm_next
    return total, events, curve


# the same loop for an environment outside ``core.envs.SHARED``: cached, its specialisation would
# sit in the index beside every other, and a process that cannot import that environment's module
# (``mlsweep serve`` after a script or the tests registered one) would fail to load run_agent at all
run_agent_in_process = in_process(run_agent.py_func)
