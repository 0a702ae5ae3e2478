"""The agents of design §3 written out plainly, equation by equation, for the tests.

Dense weight vectors, traces kept as the list of their last L vectors, SciPy's
normal and truncated-normal functions.  It draws the same random numbers in the
same order as ``core.agents`` (see its docstring) and uses the environments and
tile coder of ``core``, which are held to their own references in test_envs.py.
Slow, and meant to be read, not run in production.
"""

import math

import numpy as np
from scipy import special, stats

from core.envs import environment
from core.params import resolve_params
from core.tiles import make_tile_coder, tile_indices
from core.traces import trace_length
from core.trial import trial_streams


class TruncatedTrace:
    """z_t = sum_{k<L} lambda^k v_{t-k}: the last L pushed sparse vectors (idx, values)."""

    def __init__(self, lam, length):
        self.lam = lam
        self.length = length
        self.history = []  # newest first; None for a step that added nothing

    def push(self, idx, values):
        self.history.insert(0, None if values is None else (idx, values))
        del self.history[self.length:]

    def add_to(self, w, step):
        """w <- w + step * z_t"""
        idx, vals = [], []
        for k, entry in enumerate(self.history):
            if entry is not None:
                idx.append(entry[0])
                vals.append(self.lam**k * entry[1])
        if idx:
            np.add.at(w, np.concatenate(idx), step * np.concatenate(vals))


class Learner:
    """A weight vector with its truncated trace."""

    def __init__(self, n_features, initial, lam, threshold, features):
        self.w = np.full(n_features, float(initial))
        self.trace = TruncatedTrace(lam, trace_length(lam, threshold))
        self.features = features  # the weight of each active position

    def value(self, idx):
        return float(self.w[idx] @ self.features)


def open_uniform(rng):
    u = rng.random()
    return u if u > 0.0 else 2.0**-54


def reference_trial(env, algorithm, params, steps, seed, curve_points=10, learners=None):
    """(total_return, events, curve, record) as design §3-4 define them."""
    r = resolve_params(env, algorithm, params)
    coder = make_tile_coder(env, r)
    agent_rng, env_rng = trial_streams(seed)
    e = environment(env)
    env_p = e.make_constants(r)
    n = r["n_types"]
    width = 2.0 / n
    lows = [-1.0 + i * width for i in range(n)]
    sigma_min, sigma_max = width / 64, width / 4
    fw = coder.weights
    type_fw = np.ones_like(fw) if r.get("type_features") == "binary" else fw
    double = algorithm == "double_ac"
    thr, lw, lt = r["trace_threshold"], r["lambda_w"], r["lambda_theta"]
    nf = coder.n_features

    # initial policy: mean in the middle of the type's interval, sigma = W/8, in every state
    s0 = 2 * math.atanh(((width / 8 - sigma_min) / (sigma_max - sigma_min)) * 2 - 1)
    critic = [Learner(nf, 0.0, lw, thr, fw) for _ in range(n)]
    mu_w = [Learner(nf, (lo + width / 2) / fw.sum(), lt, thr, fw) for lo in lows]
    sig_w = [Learner(nf, s0 / fw.sum(), lt, thr, fw) for _ in range(n)]
    w_hat = Learner(nf, 0.0, lw, thr, type_fw)
    theta_hat = [Learner(nf, 0.0, lt, thr, type_fw) for _ in range(n)]

    def features(state):
        observed = state
        if e.observe is not None:  # the tiled variables are not the state itself
            observed = np.empty(len(state))
            e.observe(state, env_p, observed)
        idx = np.empty(coder.n_active, dtype=np.int32)
        tile_indices(observed, coder.low, coder.high, coder.width, coder.tiles, coder.offsets, idx)
        return idx

    def epsilon_greedy(values):
        """Algorithm 2's choice, ties broken uniformly at random (or the first, as the thesis' code)."""
        if agent_rng.random() < r["epsilon"]:
            return min(int(agent_rng.random() * n), n - 1)
        if r.get("greedy_type") == "first":
            return 0
        ties = [i for i in range(n) if values[i] == max(values)]
        return ties[min(int(agent_rng.random() * len(ties)), len(ties) - 1)] if len(ties) > 1 else ties[0]

    shared = bool(r.get("shared_critic"))
    chosen_target = r.get("type_target") == "chosen"
    state = np.empty(len(coder.low))
    e.reset(env_rng, env_p, state)
    D_next = None
    r_bar = total = 0.0
    events = 0
    rewards = np.zeros(steps)
    record = np.zeros((steps, 2))
    for t in range(steps):
        x = features(state)
        values = [c.value(x) for c in critic]
        # choose the action type D
        probs = None
        if double:
            prefs = np.array([th.value(x) for th in theta_hat])
            probs = np.exp(prefs - prefs.max()) / np.exp(prefs - prefs.max()).sum()
            D = 0
            if n > 1:
                D = int(np.searchsorted(np.cumsum(probs)[:-1], agent_rng.random(), side="right"))
        elif D_next is not None:  # SARSA over types: chosen at the end of the last step
            D = D_next
        else:
            D = epsilon_greedy(values) if n > 1 else 0
        # every type's Gaussian at s
        sigma = [sigma_min + (sigma_max - sigma_min) * (1 + math.tanh(s.value(x) / 2)) / 2 for s in sig_w]
        mu_c = [min(max(m.value(x), lo - 3 * sg), lo + width + 3 * sg)
                for m, lo, sg in zip(mu_w, lows, sigma, strict=True)]
        lo, hi = lows[D], lows[D] + width
        u = open_uniform(agent_rng)
        A, B = (lo - mu_c[D]) / sigma[D], (hi - mu_c[D]) / sigma[D]
        if r["truncated"]:
            a = min(max(float(stats.truncnorm.ppf(u, A, B, loc=mu_c[D], scale=sigma[D])), lo), hi)
            action = a
        else:
            a = mu_c[D] + sigma[D] * float(special.ndtri(u))
            action = min(max(a, lo), hi)
        record[t] = D, action

        nxt = state.copy()
        reward, terminal, event = e.step(nxt, action, env_p)
        events += bool(event)
        if terminal:
            e.reset(env_rng, env_p, nxt)
        x2 = features(nxt)
        bootstrap = not (terminal and r["reset_value"] == "zero")
        if chosen_target and n > 1:  # the next step's type, by the values before this step's update
            D_next = epsilon_greedy([c.value(x2) for c in critic])
        values2 = [c.value(x2) if bootstrap else 0.0 for c in critic]

        if double:
            delta = reward - r_bar + values2[D] - values[D]  # Algorithm 1 line 15
            if shared:  # one critic for both levels
                delta_hat = delta
            else:
                v_hat2 = w_hat.value(x2) if bootstrap else 0.0
                delta_hat = reward - r_bar + v_hat2 - w_hat.value(x)  # line 14
        elif chosen_target:
            delta = reward - r_bar + values2[D_next if n > 1 else 0] - values[D]
        else:
            greedy_next = values2[0] if r.get("greedy_type") == "first" else max(values2)
            delta = reward - r_bar + greedy_next - values[D]  # Algorithm 2 line 12
        r_bar += r["alpha_r"] * delta

        # d log pi / d theta for the chosen type, at s
        z = (a - mu_c[D]) / sigma[D]
        g_mu = g_s = 0.0
        if r["truncated"]:
            Z = special.ndtr(B) - special.ndtr(A)
            g_mu = (stats.norm.pdf(B) - stats.norm.pdf(A)) / Z
            g_s = (B * stats.norm.pdf(B) - A * stats.norm.pdf(A)) / Z
        d_mu = (z + g_mu) / sigma[D]
        sd = sigma[D] - sigma_min
        d_s = (z * z - 1 + g_s) / sigma[D] * sd * (1 - sd / (sigma_max - sigma_min))

        # traces: every type decays, only D adds its term
        for i in range(n):
            chosen = i == D
            critic[i].trace.push(x, fw if chosen else None)
            mu_w[i].trace.push(x, d_mu * fw if chosen else None)
            sig_w[i].trace.push(x, d_s * fw if chosen else None)
        # weights: every type steps along its own trace
        for i in range(n):
            critic[i].trace.add_to(critic[i].w, r["alpha_w"] * delta)
            step = r["alpha_theta"]
            if r["actor_step_scaling"] == "variance":
                lo_i, hi_i = lows[i], lows[i] + width
                if r["truncated"]:
                    A_i, B_i = (lo_i - mu_c[i]) / sigma[i], (hi_i - mu_c[i]) / sigma[i]
                    step *= float(stats.truncnorm.var(A_i, B_i, loc=mu_c[i], scale=sigma[i]))
                else:
                    step *= sigma[i] ** 2
            mu_w[i].trace.add_to(mu_w[i].w, step * delta)
            sig_w[i].trace.add_to(sig_w[i].w, step * delta)
        if double:  # Algorithm 1 lines 22-23 and 27-28, with delta_hat
            if not shared:
                w_hat.trace.push(x, type_fw)
                w_hat.trace.add_to(w_hat.w, r["alpha_w_hat"] * delta_hat)
            for d in range(n):
                theta_hat[d].trace.push(x, ((d == D) - probs[d]) * type_fw)
                theta_hat[d].trace.add_to(theta_hat[d].w, r["alpha_theta_hat"] * delta_hat)

        total += reward
        rewards[t] = reward
        state = nxt
    if learners is not None:  # for debugging: the final weights
        learners.update(critic=critic, mu=mu_w, sigma=sig_w, w_hat=w_hat, theta_hat=theta_hat)
    points = (np.arange(1, curve_points + 1) * steps) // curve_points
    curve = np.cumsum(rewards)[points - 1] / points
    return total, events, curve, record
