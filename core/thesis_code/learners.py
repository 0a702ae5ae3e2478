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
    """K truncated traces, z = sum_j decay^j scale_j phi(x_j) over the last L pushed vectors.

    The code loops over all L vectors at every step (L x T additions); here z is kept as a sum
    over the features it holds, stored over a running scale (``z_true = scale * z``) so that a
    decay costs one multiplication, and the vector that leaves the window is subtracted again
    (its features' counts say when one is gone, set exactly to 0). A step then costs the
    features in the window, which on slow states are a few times T (a window of one vector keeps
    no holders). The sums are regrouped, so the last bits differ from the code's order;
    ``tests/core/test_thesis_kernel.py`` holds the result to the plain ring of
    ``tests/reference/thesis_code.py``."""
    w: np.ndarray  # float64[K, N]: the weights
    z: np.ndarray  # float64[K, N]: the trace over scale[k]
    holders: np.ndarray  # int32[K, N]: how many kept vectors hold the feature
    live: np.ndarray  # int64[K, L * T + 1]: the features held, in no order (and a spare slot)
    slot: np.ndarray  # int32[K, N]: a held feature's place in ``live``
    hx: np.ndarray  # int64[K, L, T]: the pushed feature vectors, a ring
    hn: np.ndarray  # int64[K, L]: how many features each has (0: an empty one, or pushed with scale 0)
    ha: np.ndarray  # float64[K, L]: what each added per unit feature weight, in z's units
    meta: np.ndarray  # int64[K, 3]: how many are kept, where the newest is, how many features are held
    scale: np.ndarray  # float64[K]
    decay: np.ndarray  # float64[1]


RESCALE = 1e-100  # below this running scale, z is multiplied out (long before 1 / scale overflows)


def traces(k: int, n_features: int, n_tilings: int, decay: float, initial: np.ndarray) -> Traces:
    """K traces of ``trace_length(decay, THRESHOLD)`` entries, learner k's weights all ``initial[k]``."""
    length = trace_length(decay, THRESHOLD)
    w = np.repeat(np.asarray(initial, dtype=np.float64)[:, None], n_features, axis=1)
    return Traces(w, np.zeros((k, n_features)), np.zeros((k, n_features), dtype=np.int32),
                  np.zeros((k, length * n_tilings + 1), dtype=np.int64), np.zeros((k, n_features), dtype=np.int32),
                  np.zeros((k, length, n_tilings), dtype=np.int64), np.zeros((k, length), dtype=np.int64),
                  np.zeros((k, length)), np.zeros((k, 3), dtype=np.int64), np.ones(k), np.array([decay]))


@inlined
def value(tr, k, xs, r, n, fw):
    """Learner k's value at the features in row r of ``xs``."""
    acc = 0.0
    for i in range(n):
        acc += tr.w[k, xs[r, i]] * fw[i]
    return acc


@inlined
def push(tr, k, xs, r, n, scale, fw):
    """Decay z and add scale * phi(row r of xs); the oldest kept vector leaves once L are kept.
    A window of one vector (lambda 0) keeps no holders: the vector leaving takes its features to
    exactly 0, so z is the new vector's alone and the features held are its own."""
    # every array read here first, outside any branch: a field first read inside one makes
    # numba count references to all of them in the caller (core/compiled.py); for the same
    # reason the two kinds of window take their own loops by their ranges, not by a branch
    z, count, live, slot, hx, hn, ha, meta, scales = tr.z, tr.holders, tr.live, tr.slot, tr.hx, tr.hn, tr.ha, \
        tr.meta, tr.scale
    length = hx.shape[1]
    one = length == 1
    head = (meta[k, 1] + 1) % length
    full = meta[k, 0] == length
    meta[k, 0] += 0 if full else 1
    a = ha[k, head]
    for i in range(hn[k, head] if full and one else 0):
        z[k, hx[k, head, i]] = 0.0
    meta[k, 2] = 0 if one else meta[k, 2]
    for i in range(hn[k, head] if full and not one else 0):  # the oldest leaves
        f = hx[k, head, i]
        count[k, f] -= 1
        z[k, f] = z[k, f] - a * fw[i] if count[k, f] > 0 else 0.0
        gone = count[k, f] == 0
        last = meta[k, 2] - 1
        moved = live[k, last]
        at = slot[k, f]
        live[k, at] = moved if gone else live[k, at]
        slot[k, moved] = at if gone else slot[k, moved]
        meta[k, 2] = last if gone else meta[k, 2]
    c = scales[k] * tr.decay[0]
    rescale = c < RESCALE
    for j in range(meta[k, 2] if rescale else 0):
        z[k, live[k, j]] *= c
    for j in range(length if rescale else 0):
        ha[k, j] *= c
    c = 1.0 if rescale else c
    scales[k] = c
    meta[k, 1] = head
    m = n if scale != 0.0 else 0
    a = scale / c
    hn[k, head] = m
    ha[k, head] = a
    for i in range(m if one else 0):
        f = xs[r, i]
        hx[k, head, i] = f
        z[k, f] += a * fw[i]
        live[k, i] = f
    meta[k, 2] = m if one else meta[k, 2]
    for i in range(0 if one else m):
        f = xs[r, i]
        hx[k, head, i] = f
        z[k, f] += a * fw[i]
        new = count[k, f] == 0
        slot[k, f] = meta[k, 2] if new else slot[k, f]
        live[k, meta[k, 2]] = f if new else live[k, meta[k, 2]]
        meta[k, 2] += 1 if new else 0
        count[k, f] += 1


@inlined
def step(tr, k, delta):
    """w += delta * z."""
    d = delta * tr.scale[k]
    for j in range(tr.meta[k, 2]):
        f = tr.live[k, j]
        tr.w[k, f] += d * tr.z[k, f]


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
def distribution(ac, k, xs, r, n, fw):
    """(clipped mean, sigma, and the range's standard scores: -inf, inf when not truncated)."""
    lo, hi, s_min, s_max = ac.bounds[k, 0], ac.bounds[k, 1], ac.bounds[k, 2], ac.bounds[k, 3]
    sigma = s_min + (s_max - s_min) * (1 + math.tanh(value(ac.pref, k, xs, r, n, fw) / 2)) / 2
    mu = min(max(value(ac.mu, k, xs, r, n, fw), lo - 3 * sigma), hi + 3 * sigma)
    z_lo, z_hi = -math.inf, math.inf
    if ac.truncated[0]:
        z_lo, z_hi = (lo - mu) / sigma, (hi - mu) / sigma
    return mu, sigma, z_lo, z_hi


@inlined
def act(ac, k, rng, xs, r, fw):
    """Inverse-CDF sampling with one uniform draw (not clipped); the actor keeps the features and
    the sample."""
    n = xs.shape[1]
    mu, sigma, lo, hi = distribution(ac, k, xs, r, n, fw)
    u = uniform(rng, big_phi(lo), big_phi(hi))
    a = mu + sigma * ndtri(u)
    for i in range(n):
        ac.x[k, i] = xs[r, i]
    ac.n[k] = n
    ac.a[k] = a
    return a


@inlined
def gradients(ac, k, xs, r, n, a, fw):
    """(d log pi / d mu, d log pi / d preference, the distribution's variance) at row r of xs and a."""
    mu, sigma, lo, hi = distribution(ac, k, xs, r, n, fw)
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


@compiled
def low_level_step(cr, ac, chosen, xs, reward, terminal, stale, best_bootstrap, fw):
    """The low level of design §13: the chosen critic's TD error from ``r + V(s') - V_chosen(s)``,
    V(s') the best type's or the chosen one's (s' the features in row 0 of ``xs``); ``stale``:
    only the chosen critic pushes and steps, every actor relearns its own last sample; else every
    trace decays, only the chosen adds its term, every learner steps (the others at the chosen
    actor's sample). Every critic then sees x'."""
    # no learner is reached through a branch: numba would count references to its arrays
    # (core/compiled.py); which learners move is in the loops' ranges and scales instead
    t = xs.shape[1]
    k_types = cr.x.shape[0]
    tr, mu, pref, x_acted = cr.tr, ac.mu, ac.pref, ac.x
    ahead = value(tr, chosen, xs, 0, t, fw)
    for k in range(k_types if best_bootstrap else 0):
        ahead = max(ahead, value(tr, k, xs, 0, t, fw))
    delta = reward + (0.0 if terminal else ahead) - value(tr, chosen, cr.x, chosen, t, fw)
    for k in range(chosen if stale else 0, chosen + 1 if stale else k_types):
        push(tr, k, cr.x, k, t, 1.0 if k == chosen else 0.0, fw)
        step(tr, k, cr.alpha[0] * delta)
    for k in range(ac.n.shape[0]):
        row = k if stale else chosen  # where it learns: its own last sample, or the chosen actor's
        n, a = ac.n[row], ac.a[row]
        d_mu, d_pref, variance = gradients(ac, k, x_acted, row, n, a, fw)
        scale = 1.0 if stale or k == chosen else 0.0
        push(mu, k, x_acted, row, n, d_mu * scale, fw)
        step(mu, k, ac.alpha[0] * variance * delta)
        push(pref, k, x_acted, row, n, d_pref * scale, fw)
        step(pref, k, ac.alpha[0] * variance * delta)
    for k in range(k_types):
        for i in range(t):
            cr.x[k, i] = xs[0, i]
    return delta
