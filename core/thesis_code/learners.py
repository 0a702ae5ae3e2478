"""The thesis code's learners (design §13), compiled: its truncated accumulating traces, the TD
critics over them and its Gaussian actors. A group of K learners of one kind shares arrays,
learner k in row k; a feature vector is the active feature of each tiling, weighted by the
tilings' weights ``fw``; a learner that has not acted yet has an empty one (``n`` 0)."""

import math
from typing import NamedTuple

import numpy as np

from core.compiled import compiled, inlined
from core.policy import ndtri
from core.thesis_code.mt19937 import uniform
from core.traces import trace_length

THRESHOLD = 0.05  # the code truncates a trace where decay^k falls below it


class Traces(NamedTuple):
    w: np.ndarray  # float64[K, N]: the weights
    hx: np.ndarray  # int64[K, L, T]: the pushed feature vectors, a ring
    hn: np.ndarray  # int64[K, L]: how many features each has (0: an empty one)
    hs: np.ndarray  # float64[K, L]: the scale each was pushed with
    meta: np.ndarray  # int64[K, 2]: how many are kept, where the newest is
    decay: np.ndarray  # float64[1]


def traces(k: int, n_features: int, n_tilings: int, decay: float, initial: np.ndarray) -> Traces:
    """K traces of ``trace_length(decay, THRESHOLD)`` entries, learner k's weights all ``initial[k]``."""
    length = trace_length(decay, THRESHOLD)
    w = np.repeat(np.asarray(initial, dtype=np.float64)[:, None], n_features, axis=1)
    return Traces(w, np.zeros((k, length, n_tilings), dtype=np.int64), np.zeros((k, length), dtype=np.int64),
                  np.zeros((k, length)), np.zeros((k, 2), dtype=np.int64), np.array([decay]))


@inlined
def value(tr, k, x, n, fw):
    acc = 0.0
    for i in range(n):
        acc += tr.w[k, x[i]] * fw[i]
    return acc


@inlined
def push(tr, k, x, n, scale):
    length = tr.hx.shape[1]
    head = (tr.meta[k, 1] + 1) % length
    tr.meta[k, 1] = head
    if tr.meta[k, 0] < length:
        tr.meta[k, 0] += 1
    tr.hx[k, head, :n] = x[:n]
    tr.hn[k, head] = n
    tr.hs[k, head] = scale


@inlined
def step(tr, k, delta, fw):
    """w += delta * z, z = sum_j decay^j scale_j phi(x_j) over the kept entries, newest first."""
    length = tr.hx.shape[1]
    for j in range(tr.meta[k, 0]):
        pos = (tr.meta[k, 1] - j + length) % length
        c = delta * math.pow(tr.decay[0], j) * tr.hs[k, pos]
        for i in range(tr.hn[k, pos]):
            tr.w[k, tr.hx[k, pos, i]] += c * fw[i]


class Critics(NamedTuple):
    tr: Traces
    x: np.ndarray  # int64[K, T]: the features each last saw
    alpha: np.ndarray  # float64[1]


class Actors(NamedTuple):
    mu: Traces
    pref: Traces
    bounds: np.ndarray  # float64[K, 4]: a_min, a_max, sigma_min, sigma_max
    x: np.ndarray  # int64[K, T]: the features each last acted at
    n: np.ndarray  # int64[K]: T once it has acted, else 0
    a: np.ndarray  # float64[K]: the sample it last drew
    alpha: np.ndarray  # float64[1]
    truncated: np.ndarray  # bool[1]


def actors(bounds: np.ndarray, mu0: np.ndarray, sigma0: np.ndarray, fw: np.ndarray, n_features: int, decay: float,
           alpha: float, truncated: bool) -> Actors:
    """Gaussian actors (row k: a_min, a_max, sigma_min, sigma_max) whose every state starts at mean
    ``mu0[k]`` and sigma ``sigma0[k]``."""
    k, t = len(bounds), len(fw)
    total = sum(fw.tolist())  # as the code sums them, left to right
    pref0 = [math.log((s0 - lo) / (hi - s0)) for s0, lo, hi in zip(sigma0, bounds[:, 2], bounds[:, 3], strict=True)]
    return Actors(traces(k, n_features, t, decay, np.array([m / total for m in mu0])),
                  traces(k, n_features, t, decay, np.array([p / total for p in pref0])),
                  np.ascontiguousarray(bounds, dtype=np.float64), np.zeros((k, t), dtype=np.int64),
                  np.zeros(k, dtype=np.int64), np.zeros(k), np.array([alpha]), np.array([truncated]))


SQRT2 = math.sqrt(2)
SQRT2PI = math.sqrt(2 * math.pi)


@inlined
def phi(x):
    return math.exp(-0.5 * x * x) / SQRT2PI


@inlined
def big_phi(x):
    return 0.5 * math.erfc(-x / SQRT2)


@inlined
def distribution(ac, k, x, n, fw):
    """(clipped mean, sigma, and the range's standard scores: -inf, inf when not truncated)."""
    lo, hi, s_min, s_max = ac.bounds[k, 0], ac.bounds[k, 1], ac.bounds[k, 2], ac.bounds[k, 3]
    sigma = s_min + (s_max - s_min) * (1 + math.tanh(value(ac.pref, k, x, n, fw) / 2)) / 2
    mu = min(max(value(ac.mu, k, x, n, fw), lo - 3 * sigma), hi + 3 * sigma)
    if ac.truncated[0]:
        return mu, sigma, (lo - mu) / sigma, (hi - mu) / sigma
    return mu, sigma, -math.inf, math.inf


@inlined
def act(ac, k, rng, x, fw):
    """Inverse-CDF sampling with one uniform draw (not clipped); the actor keeps x and the sample."""
    n = x.shape[0]
    mu, sigma, lo, hi = distribution(ac, k, x, n, fw)
    u = uniform(rng, big_phi(lo), big_phi(hi))
    a = mu + sigma * ndtri(u)
    ac.x[k, :] = x
    ac.n[k] = n
    ac.a[k] = a
    return a


@inlined
def gradients(ac, k, x, n, a, fw):
    """(d log pi / d mu, d log pi / d preference, the distribution's variance) at x and a."""
    mu, sigma, lo, hi = distribution(ac, k, x, n, fw)
    z = (a - mu) / sigma
    g_mu = 0.0
    g_sigma = 0.0
    if ac.truncated[0]:
        mass = big_phi(hi) - big_phi(lo)
        p_lo, p_hi = phi(lo) / mass, phi(hi) / mass
        g_mu = p_hi - p_lo
        g_sigma = hi * p_hi - lo * p_lo
        if not math.isfinite(g_sigma):
            g_sigma = 0.0
    s_min, span = ac.bounds[k, 2], ac.bounds[k, 3] - ac.bounds[k, 2]
    variance = sigma * sigma * (1 - g_sigma - g_mu * g_mu)
    d_pref = (z * z - 1 + g_sigma) / sigma * (sigma - s_min) * (1 - (sigma - s_min) / span)
    return (z + g_mu) / sigma, d_pref, variance


@inlined
def learn(ac, k, delta, fw):
    """A step at the features and sample it last acted at, with the current weights."""
    n = ac.n[k]
    x = ac.x[k]
    d_mu, d_pref, variance = gradients(ac, k, x, n, ac.a[k], fw)
    size = ac.alpha[0] * variance
    push(ac.mu, k, x, n, d_mu)
    step(ac.mu, k, size * delta, fw)
    push(ac.pref, k, x, n, d_pref)
    step(ac.pref, k, size * delta, fw)


@compiled
def low_level_step(cr, ac, chosen, x_next, reward, terminal, stale, best_bootstrap, fw):
    """The low level of design §13: the chosen critic's TD error from ``r + V(s') - V_chosen(s)``,
    V(s') the best type's or the chosen one's; ``stale``: only the chosen critic pushes and
    steps, every actor relearns its own last sample; else every trace decays, only the chosen
    adds its term, every learner steps (the others at the chosen actor's sample). Every critic
    then sees x'."""
    t = x_next.shape[0]
    k_types = cr.x.shape[0]
    ahead = value(cr.tr, chosen, x_next, t, fw)
    if best_bootstrap:
        for k in range(k_types):
            ahead = max(ahead, value(cr.tr, k, x_next, t, fw))
    delta = reward + (0.0 if terminal else ahead) - value(cr.tr, chosen, cr.x[chosen], t, fw)
    if stale:
        push(cr.tr, chosen, cr.x[chosen], t, 1.0)
        step(cr.tr, chosen, cr.alpha[0] * delta, fw)
        for k in range(ac.n.shape[0]):
            learn(ac, k, delta, fw)
    else:
        for k in range(k_types):
            push(cr.tr, k, cr.x[k], t, 1.0 if k == chosen else 0.0)
            step(cr.tr, k, cr.alpha[0] * delta, fw)
        at = ac.x[chosen].copy()
        n, a = ac.n[chosen], ac.a[chosen]
        for k in range(ac.n.shape[0]):
            d_mu, d_pref, variance = gradients(ac, k, at, n, a, fw)
            scale = 1.0 if k == chosen else 0.0
            push(ac.mu, k, at, n, d_mu * scale)
            step(ac.mu, k, ac.alpha[0] * variance * delta, fw)
            push(ac.pref, k, at, n, d_pref * scale)
            step(ac.pref, k, ac.alpha[0] * variance * delta, fw)
    for k in range(k_types):
        cr.x[k, :] = x_next
    return delta
