"""Tile coding of design §2: a bias tile, every single variable and every pair.

Variable ``i`` has range ``[lo_i, hi_i]`` split into ``n_i`` tiles of width
``w_i``; values are clipped into the range.  A subspace ``S`` (the empty set, a
variable, a pair) has ``k^|S|`` tilings, one per offset vector ``o`` with
``o_i in 0..k-1``; in a tiling the cell of variable ``i`` is
``floor((x_i - lo_i) / w_i + o_i / k)`` (``n_i + 1`` cells), and the tiling adds
one active feature.

Layout of the active list: position 0 the bias; then for each variable ``i`` its
``k`` tilings (offset ``o`` ascending); then for each pair ``i < j`` (lexicographic)
its ``k^2`` tilings, tiling ``m`` having ``o_i = m // k``, ``o_j = m % k``.  Layout of
the feature vector: the bias, each variable's block, each pair's block, in the same
order; a variable's feature for cell ``c`` at offset ``o`` is ``c * k + o`` in its
block, a pair's for cells ``(c_i, c_j)`` at offsets ``(o_i, o_j)`` is
``o_i * k * cells + (c_i * (n_j + 1) + c_j) * k + o_j`` (``cells = (n_i + 1)(n_j + 1)``).
Neighbouring offsets of the last variable sit side by side: a state's tile at offset
``o + 1`` is the same cell as at ``o`` or the next, so the tilings that change together
when one variable crosses a tile share cache lines (fewer misses, the same results).

Each active feature of subspace ``S`` weighs ``k^(-|S| * exponent)``, and the
active weights are scaled to unit L2 norm, so every subspace carries equal
weight.  The weights do not depend on the state: there are three *classes* of
active position (bias, single, pair), each with one weight.
"""

import math
from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np

from core.compiled import compiled, inlined
from core.params import feature_count, tile_variables


class TileCoder(NamedTuple):
    low: np.ndarray  # float64[d]
    high: np.ndarray  # float64[d]
    width: np.ndarray  # float64[d]
    tiles: np.ndarray  # int64[d]
    offsets: int
    n_features: int
    sizes: np.ndarray  # int64[3]: active positions per weight class (bias, singles, pairs)
    class_weights: np.ndarray  # float64[3]: the weight of each class

    @property
    def n_active(self) -> int:
        return int(self.sizes.sum())

    @property
    def weights(self) -> np.ndarray:
        """The weight of each active position, in the order of ``tile_indices``."""
        return np.repeat(self.class_weights, self.sizes)


def class_sizes(n_vars: int, offsets: int) -> np.ndarray:
    """Active positions of each weight class: the bias, the single variables, the pairs."""
    return np.array([1, n_vars * offsets, n_vars * (n_vars - 1) // 2 * offsets**2], dtype=np.int64)


def class_weights(n_vars: int, offsets: int, exponent: float, normalize: bool) -> np.ndarray:
    """The weight of an active feature of each class; the same for every state."""
    if not normalize:
        return np.ones(3)
    per = np.array([1.0, float(offsets) ** -exponent, float(offsets) ** (-2 * exponent)])
    return per / math.sqrt(float(np.sum(class_sizes(n_vars, offsets) * per * per)))


def make_tile_coder(env: str, resolved: Mapping[str, Any]) -> TileCoder:
    """The tile coder of a resolved parameter set (see ``core.params``)."""
    variables = tile_variables(env, resolved)
    low = np.array([lo for lo, _, _ in variables])
    high = np.array([hi for _, hi, _ in variables])
    tiles = np.array([n for _, _, n in variables], dtype=np.int64)
    k = int(resolved["offsets"])
    weights = class_weights(
        len(variables), k, resolved["tile_weight_exponent"], resolved["normalize_features"]
    )
    return TileCoder(low, high, (high - low) / tiles, tiles, k, feature_count(env, resolved),
                     class_sizes(len(variables), k), weights)


@compiled
def tile_indices(state, low, high, width, tiles, k, out):
    """Write the active feature indices of ``state`` into ``out`` (int32[n_active])."""
    cell = np.empty((state.shape[0], k), dtype=np.int64)
    tile_indices_into(state, low, high, width, tiles, k, out, cell)


@compiled
def tile_indices_into(state, low, high, width, tiles, k, out, cell):
    """``tile_indices`` with the scratch array ``cell`` (int64[d, k]) given."""
    tile_cells(state, low, high, width, tiles, k, cell)
    # every position changes from "no cell" (-1) to the state's own
    n = out.shape[0]
    out[0] = 0
    changed_positions(np.full_like(cell, -1), cell, tiles, k, out, np.empty(n, dtype=np.int64),
                      np.empty(n, dtype=out.dtype), np.empty_like(cell), np.empty(cell.shape[0], dtype=np.int64))


@compiled
def tile_cells(state, low, high, width, tiles, k, cell):
    """cell[i, o] = the cell of variable ``i`` in its tilings at offset ``o``."""
    for i in range(state.shape[0]):
        x = min(max(state[i], low[i]), high[i])
        scaled = (x - low[i]) / width[i]
        for o in range(k):
            c = int(math.floor(scaled + o / k))
            cell[i, o] = min(max(c, 0), tiles[i])


@compiled
def changed_positions(cell, cell_new, tiles, k, idx, changed, old, moved, n_moved):
    """Move ``idx`` (the active features of the state with cells ``cell``) to the state
    with cells ``cell_new``; returns m, with the changed positions, ascending, in
    ``changed[:m]`` and their previous features in ``old[:m]``.

    A pair tiling changes exactly where one of its two cells does, so the work grows
    with the changed cells and positions, not with the active count.  ``moved``
    (int64[d, k]) and ``n_moved`` (int64[d]) are scratch: each variable's changed offsets."""
    d = cell.shape[0]
    # positions and counts unsigned: numba tests every signed index for Python's a[-1]
    step = np.uint64(k)
    one = np.uint64(1)
    m = np.uint64(0)
    pos = np.uint64(1)
    base = 1
    for i in range(d):
        n = tiles[i] + 1
        n_moved[i] = 0
        for o in range(k):
            if cell_new[i, o] != cell[i, o]:
                moved[i, n_moved[i]] = o
                n_moved[i] += 1
                record_change(changed, old, idx, m, pos + np.uint64(o), base + cell_new[i, o] * k + o)
                m += one
        pos += step
        base += k * n
    if m == 0:
        return 0
    for i in range(d):
        for j in range(i + 1, d):
            nj = tiles[j] + 1
            block = (tiles[i] + 1) * nj
            for oi in range(k):
                row = base + oi * k * block + cell_new[i, oi] * nj * k
                every = cell_new[i, oi] != cell[i, oi]  # every tiling of this row, else j's moved ones
                for q in range(k if every else n_moved[j]):
                    oj = q if every else moved[j, q]
                    record_change(changed, old, idx, m, pos + np.uint64(oj), row + cell_new[j, oj] * k + oj)
                    m += one
                pos += step
            base += k * k * block
    return np.int64(m)


@inlined
def record_change(changed, old, idx, m, at, feature):
    """Log position ``at``'s change to ``feature`` as change m (its old feature in ``old``)."""
    changed[m] = at
    old[m] = idx[at]
    idx[at] = feature
