"""Truncated accumulating eligibility traces at a cost per step that does not grow with L.

SPEC §3: each learner keeps ``z_t = sum_{k<L} lambda^k v_{t-k}`` with
``v_j = g_j x(s_j)`` (sparse: one active feature per tiling) and steps
``w <- w + a_t d_t z_t`` (``a_t d_t`` = step size times TD error).  Looping over
the L stored vectors every step costs O(L * active features); instead the sum is
regrouped by vector.  Vector ``j`` ends up contributing
``v_j * sum_{t=j}^{j+L-1} a_t d_t lambda^(t-j)``; relative to a reference step
``T <= j`` that is ``lambda^(T-j) v_j (S_t - S_{j-1})`` with the scalar running sum
``S_t = sum_{T<tau<=t} a_tau d_tau lambda^(tau-T)``.  So each learner keeps per
feature three numbers (w, y, p), the true weight being ``w + S y - p``:

- push ``v_t``: ``y += lambda^(T-t) v_t`` and ``p += lambda^(T-t) S v_t`` (O(active));
- step: ``S += a_t d_t lambda^(t-T)`` (O(1));
- expire ``v_{t-L+1}`` once its L steps are over: fold its final contribution into
  ``w`` and take it out of ``y`` and ``p`` (O(active));
- every ``R`` steps rebase ``T`` to now, so ``lambda^(T-t)`` stays below ~64 and the
  cancellation in ``S y - p`` loses under two digits: flush ``S y - p`` into ``w`` for
  every feature touched since the last rebase and push the live vectors again
  (O((L + R) * active) every R steps, O(active) amortised).

Learners that share a decay rate and a state (a critic of every type, say) form a
*group* and share one table ``wyp[feature, learner, (w, y, p)]``, so that one pass
over the active features serves them all.  A learner that adds nothing at a step
(an unchosen type) pushes ``g = 0``: its trace still decays and its weights still
step.  ``L == 1`` (lambda 0) needs no trace at all: the step is applied directly.
"""

import math
from typing import NamedTuple

import numpy as np
from numba import njit

# lambda^-R may reach this before a rebase: the factor of precision given up.
REBASE_GROWTH = 64.0


def trace_length(lam: float, threshold: float) -> int:
    """L = ceil(ln(threshold) / ln(lambda)), and 1 for lambda = 0 (SPEC §3)."""
    if lam == 0.0:
        return 1
    return max(1, math.ceil(math.log(threshold) / math.log(lam)))


def rebase_interval(lam: float, length: int) -> int:
    if length == 1:
        return 1
    return max(1, int(math.log(REBASE_GROWTH) / -math.log(lam)))


class Group(NamedTuple):
    wyp: np.ndarray  # float64[n_features, K, 3]
    fwk: np.ndarray  # float64[K, n_active]: each learner's weight of each active position
    ring_idx: np.ndarray  # int32[ring, n_active]: the pushed vectors' features
    ring_g: np.ndarray  # float64[ring, K]: their coefficients g
    ring_b: np.ndarray  # float64[ring, K]: S when pushed
    ring_a: np.ndarray  # float64[ring]: lambda^(T - j)
    s: np.ndarray  # float64[K]: the running sums S
    meta: np.ndarray  # int64[3]: L, R, T
    pw: np.ndarray  # float64: lambda^m, m = 0 .. R + L
    ipw: np.ndarray  # float64: lambda^-m, m = 0 .. R


def make_group(
    n_features: int, fwk: np.ndarray, lam: float, threshold: float, initial: np.ndarray
) -> Group:
    """A group of ``len(fwk)`` learners, weights starting at ``initial[k]`` on every feature."""
    k, n_active = fwk.shape
    length = trace_length(lam, threshold)
    r = rebase_interval(lam, length)
    ring = r + length
    wyp = np.zeros((n_features, k, 3))
    wyp[:, :, 0] = initial[None, :]
    m = np.arange(r + length + 1, dtype=np.float64)
    pw = lam**m if length > 1 else np.ones(1)
    ipw = lam ** -m[: r + 1] if length > 1 else np.ones(1)
    return Group(
        wyp, np.ascontiguousarray(fwk, dtype=np.float64),
        np.zeros((ring, n_active), dtype=np.int32), np.zeros((ring, k)), np.zeros((ring, k)),
        np.zeros(ring), np.zeros(k), np.array([length, r, 0], dtype=np.int64), pw, ipw,
    )


@njit(cache=True)
def group_values(wyp, s, fwk, idx, out):
    """out[k] = w_k . x(s) for every learner k of the group (true weights)."""
    n_k = wyp.shape[1]
    for k in range(n_k):
        out[k] = 0.0
    for i in range(idx.shape[0]):
        f = idx[i]
        for k in range(n_k):
            out[k] += fwk[k, i] * (wyp[f, k, 0] + s[k] * wyp[f, k, 1] - wyp[f, k, 2])


@njit(cache=True)
def _add_vector(wyp, fwk, idx, g, scale, b):
    """y += scale g fw and p += scale b g fw on the features of idx."""
    n_k = wyp.shape[1]
    for i in range(idx.shape[0]):
        f = idx[i]
        for k in range(n_k):
            if g[k] != 0.0:
                c = scale * g[k] * fwk[k, i]
                wyp[f, k, 1] += c
                wyp[f, k, 2] += c * b[k]


@njit(cache=True)
def group_step(wyp, fwk, ring_idx, ring_g, ring_b, ring_a, s, meta, pw, ipw, t, idx, g, step):
    """Push v_t = g_k x(s_t) for every learner and apply w += step_k z_t (step = alpha delta)."""
    length, r, big_t = meta[0], meta[1], meta[2]
    n_k = wyp.shape[1]
    if length == 1:
        for i in range(idx.shape[0]):
            f = idx[i]
            for k in range(n_k):
                if g[k] != 0.0:
                    wyp[f, k, 0] += step[k] * g[k] * fwk[k, i]
        return
    ring = ring_a.shape[0]
    slot = t % ring
    a = ipw[t - big_t]
    ring_idx[slot, :] = idx
    ring_a[slot] = a
    for k in range(n_k):
        ring_g[slot, k] = g[k]
        ring_b[slot, k] = s[k]
    _add_vector(wyp, fwk, idx, g, a, s)
    lam_now = pw[t - big_t]
    for k in range(n_k):
        s[k] += step[k] * lam_now
    j = t - length + 1
    if j >= 0:
        _expire(wyp, fwk, ring_idx, ring_g, ring_b, ring_a, s, j % ring)
    if t - big_t == r:
        _rebase(wyp, fwk, ring_idx, ring_g, ring_b, ring_a, s, meta, pw, t)


@njit(cache=True)
def _expire(wyp, fwk, ring_idx, ring_g, ring_b, ring_a, s, slot):
    n_k = wyp.shape[1]
    a = ring_a[slot]
    for i in range(ring_idx.shape[1]):
        f = ring_idx[slot, i]
        for k in range(n_k):
            gk = ring_g[slot, k]
            if gk != 0.0:
                c = a * gk * fwk[k, i]
                bk = ring_b[slot, k]
                wyp[f, k, 0] += c * (s[k] - bk)
                wyp[f, k, 1] -= c
                wyp[f, k, 2] -= c * bk


@njit(cache=True)
def _rebase(wyp, fwk, ring_idx, ring_g, ring_b, ring_a, s, meta, pw, t):
    length, old_t = meta[0], meta[2]
    ring = ring_a.shape[0]
    n_k = wyp.shape[1]
    # every feature touched since the last rebase: flush S y - p into w (idempotent)
    for j in range(max(0, old_t - length + 2), t + 1):
        slot = j % ring
        for i in range(ring_idx.shape[1]):
            f = ring_idx[slot, i]
            for k in range(n_k):
                wyp[f, k, 0] += s[k] * wyp[f, k, 1] - wyp[f, k, 2]
                wyp[f, k, 1] = 0.0
                wyp[f, k, 2] = 0.0
    for k in range(n_k):
        s[k] = 0.0
    meta[2] = t
    # the live vectors again, relative to the new reference step
    for j in range(max(0, t - length + 2), t + 1):
        slot = j % ring
        ring_a[slot] = pw[t - j]
        for k in range(n_k):
            ring_b[slot, k] = 0.0
        _add_vector(wyp, fwk, ring_idx[slot], ring_g[slot], pw[t - j], s)
