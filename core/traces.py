"""Truncated accumulating eligibility traces at a cost per step that does not grow with L.

SPEC §3: each learner keeps ``z_t = sum_{k<L} lambda^k v_{t-k}`` with
``v_j = g_j x(s_j)`` and steps ``w <- w + step_t z_t`` (``step_t`` = step size
times TD error).  Looping over the L stored vectors every step costs
O(L x active features).  Regrouped by vector, the same sum says that ``v_j``
adds ``c_j v_j`` to ``w`` in all, with ``c_j = sum_{t=j}^{j+L-1} step_t lambda^(t-j)``.
So each learner keeps

- ``w``: the *committed* weights, holding every vector whose L steps are over;
- for each of its last L vectors, the scalar ``c_j`` summed so far (O(L) scalars a step).

A vector is written into ``w`` once, when its L steps end (O(active)).  The true
weights are ``w + sum_j c_j v_j`` over the pending vectors, and their value at a
state ``s`` needs ``x(s_j) . x(s)`` for each pending ``j``.  Every tiling has one
active feature in a block of its own, so that product is a sum over the tilings
where the two states share their tile, and each class of tiling (bias, single,
pair; ``core.tiles``) has one weight: ``x(s_j) . x(s) = sum_class weight^2 *
matches``, with integer match counts.  When the state moves only the tilings whose
tile changed alter the counts, so they are kept up to date in O(changed x L)
integer operations — exact, with no drift.

The *history* (the last states' active features and their match counts with the
current state) is shared by every learner; learners with one decay rate form a
*group* with a table ``w[feature, learner]``, so one pass over the active
features serves them all.  A learner that adds nothing at a step (an unchosen
type) pushes ``g = 0``: its trace still decays and its weights still step.
"""

import math
from typing import NamedTuple

import numpy as np
from numba import njit


def trace_length(lam: float, threshold: float) -> int:
    """L = ceil(ln(threshold) / ln(lambda)), and 1 for lambda = 0 (SPEC §3)."""
    if lam == 0.0:
        return 1
    return max(1, math.ceil(math.log(threshold) / math.log(lam)))


class History(NamedTuple):
    # int32[n_active, ring]: active features of the state of step j in column j % ring
    # (position-major, so that one position's features over the last steps are contiguous)
    ring_idx: np.ndarray
    count: np.ndarray  # int64[3, ring]: per class, tilings where that state shares the current tile
    sizes: np.ndarray  # int64[3]: active positions per class (bias, singles, pairs)


class Group(NamedTuple):
    w: np.ndarray  # float64[n_features, K]: committed weights
    cw: np.ndarray  # float64[K, 3]: the weight of each class, per learner
    cw2: np.ndarray  # float64[K, 3]: the squared weight of each class, per learner
    ring_g: np.ndarray  # float64[ring, K]: the pushed vectors' coefficients g
    ring_c: np.ndarray  # float64[ring, K]: their sums c so far
    pw: np.ndarray  # float64[L]: lambda^m


def make_history(n_active: int, sizes: np.ndarray, longest: int) -> History:
    ring = longest + 1
    return History(np.zeros((n_active, ring), dtype=np.int32), np.zeros((3, ring), dtype=np.int64),
                   sizes.astype(np.int64))


def make_group(n_features: int, class_w: np.ndarray, lam: float, threshold: float,
               ring: int, initial: np.ndarray) -> Group:
    """A group of ``len(class_w)`` learners (``class_w[k]``: its 3 class weights), weights
    starting at ``initial[k]`` on every feature."""
    k = len(class_w)
    length = trace_length(lam, threshold)
    w = np.empty((n_features, k))
    w[:, :] = initial[None, :]
    return Group(w, np.ascontiguousarray(class_w), class_w**2, np.zeros((ring, k)), np.zeros((ring, k)),
                 lam ** np.arange(length, dtype=np.float64))


@njit(cache=True)
def committed_values(w, cw, sizes, idx, out):
    """out[k] = w_k . x(s) over the committed weights only."""
    for k in range(w.shape[1]):
        total = 0.0
        i = 0
        for cls in range(3):
            end = i + sizes[cls]
            # four running sums in a fixed order: fast, and the same on every machine
            a0 = a1 = a2 = a3 = 0.0
            while i + 4 <= end:
                a0 += w[idx[i], k]
                a1 += w[idx[i + 1], k]
                a2 += w[idx[i + 2], k]
                a3 += w[idx[i + 3], k]
                i += 4
            while i < end:
                a0 += w[idx[i], k]
                i += 1
            total += cw[k, cls] * ((a0 + a1) + (a2 + a3))
        out[k] = total


@njit(cache=True)
def add_pending(ring_g, ring_c, cw2, count, first, last, out):
    """out[k] += sum_{j=first..last} c_jk g_jk x(s_j).x(s): the pending vectors' share of the value."""
    ring = ring_g.shape[0]
    for j in range(max(first, 0), last + 1):
        slot = j % ring
        for k in range(ring_g.shape[1]):
            g = ring_g[slot, k]
            if g != 0.0:
                overlap = cw2[k, 0] * count[0, slot] + cw2[k, 1] * count[1, slot] + cw2[k, 2] * count[2, slot]
                out[k] += ring_c[slot, k] * g * overlap


@njit(cache=True)
def move_to(ring_idx, count, sizes, t, idx_now, idx_new):
    """Store the state of step t+1 and make every stored state's match counts refer to it."""
    ring = ring_idx.shape[1]
    n0 = sizes[0]
    n01 = sizes[0] + sizes[1]
    for p in range(ring_idx.shape[0]):
        old = idx_now[p]
        new = idx_new[p]
        if old != new:
            cls = 0 if p < n0 else (1 if p < n01 else 2)
            # over all columns at once: a stale column's counts are reset before use
            for slot in range(ring):
                e = ring_idx[p, slot]
                count[cls, slot] += (1 if e == new else 0) - (1 if e == old else 0)
    nxt = (t + 1) % ring
    for p in range(ring_idx.shape[0]):
        ring_idx[p, nxt] = idx_new[p]
    # the new state matches itself everywhere (it is the current state from now on)
    for cls in range(3):
        count[cls, nxt] = sizes[cls]


@njit(cache=True)
def step_group(w, cw, cw2, ring_g, ring_c, pw, ring_idx, count, sizes, t, g, step, values_next, scratch):
    """Push v_t = g_k x(s_t), apply w_k += step_k z_t, and commit the vector whose L steps end.

    ``values_next`` (the committed values at the new state) gets the committed vector's share.
    """
    ring = ring_g.shape[0]
    length = pw.shape[0]
    n_k = w.shape[1]
    slot = t % ring
    for k in range(n_k):
        ring_g[slot, k] = g[k]
        ring_c[slot, k] = 0.0
    for j in range(max(t - length + 1, 0), t + 1):
        s = j % ring
        lam = pw[t - j]
        for k in range(n_k):
            ring_c[s, k] += step[k] * lam
    j = t - length + 1
    if j < 0:
        return
    s = j % ring
    # scratch[cls, k]: what the committed vector adds to each of its features, by class
    live = False
    for k in range(n_k):
        coef = ring_c[s, k] * ring_g[s, k]
        live = live or coef != 0.0
        for cls in range(3):
            scratch[cls, k] = coef * cw[k, cls]
    if live:
        i = 0
        for cls in range(3):
            end = i + sizes[cls]
            while i < end:
                f = ring_idx[i, s]
                for k in range(n_k):
                    w[f, k] += scratch[cls, k]
                i += 1
    for k in range(n_k):
        if ring_g[s, k] != 0.0:
            overlap = cw2[k, 0] * count[0, s] + cw2[k, 1] * count[1, s] + cw2[k, 2] * count[2, s]
            values_next[k] += ring_c[s, k] * ring_g[s, k] * overlap
