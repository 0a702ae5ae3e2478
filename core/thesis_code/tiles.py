"""The thesis code's tile coder (Shariff's, design §13), compiled: every tiling of every subspace
laid out once as arrays, and the active features of a state found from them."""

import itertools
import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from core.compiled import compiled


class Dimension(NamedTuple):
    signed: bool
    bounded: bool
    width: float
    tiles: int
    offsets: int

    @property
    def cells(self) -> int:
        return self.tiles * (2 if self.signed else 1) + (1 if self.bounded else 0)


class CodeTiles(NamedTuple):
    lo: np.ndarray  # float64[D]: each dimension's clip
    hi: np.ndarray
    width: np.ndarray  # float64[D]
    cells: np.ndarray  # int64[D]
    dims: np.ndarray  # int64[T, 2]: the tiling's dimensions (-1: none)
    shift: np.ndarray  # float64[T, 2]: its offset along each, width * o / offsets
    base: np.ndarray  # int64[T]: its first feature
    weights: np.ndarray  # float64[T]: its active feature's weight (unit L2 norm over the tilings)
    total: int


def code_tiles(dims: tuple[Dimension, ...], subspaces: tuple[int, ...] = (0, 1, 2),
               exponent: float = 0.5) -> CodeTiles:
    """Every tiling in the code's order: subspace sizes in turn, subspaces lexicographic, offset
    vectors with the last dimension changing fastest; cells numbered first dimension fastest."""
    hi = np.array([d.width * d.tiles - 1e-8 for d in dims])
    return _layout(np.where([d.signed for d in dims], -hi, 0.0), hi, np.array([d.width for d in dims]),
                   [d.cells for d in dims], [d.offsets for d in dims],
                   lambda i, o: dims[i].width * o / dims[i].offsets, subspaces, exponent)


def grid_tiles(low: np.ndarray, high: np.ndarray, tiles: np.ndarray, offsets: int) -> CodeTiles:
    """The correct agents' tile coder (design §2) in the code's layout: each variable clipped to
    [low, high] and split into ``tiles``, its tiling at offset o shifted by o / offsets of a tile
    (cell ``floor((x - low) / width + o / offsets)``, ``tiles + 1`` cells). The same tilings and
    weights as core.tiles, numbered in the code's order."""
    width = (high - low) / tiles
    return _layout(np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64), width,
                   [int(n) + 1 for n in tiles], [offsets] * len(low),
                   lambda i, o: low[i] - width[i] * o / offsets, (0, 1, 2), 0.5)


def _layout(lo: np.ndarray, hi: np.ndarray, width: np.ndarray, cells: list[int], offsets: list[int],
            shift: Callable[[int, int], float], subspaces: tuple[int, ...], exponent: float) -> CodeTiles:
    rows: list[tuple[list[int], list[float], int, int]] = []
    base = 0
    for d in subspaces:
        for subspace in itertools.combinations(range(len(cells)), d):
            count = math.prod(offsets[i] for i in subspace)
            size = math.prod(cells[i] for i in subspace)
            for vector in itertools.product(*(range(offsets[i]) for i in subspace)):
                rows.append((list(subspace), [shift(i, o) for i, o in zip(subspace, vector, strict=True)], count,
                             base))
                base += size
    raw = [count ** -exponent for _, _, count, _ in rows]
    norm = math.sqrt(sum(r * r for r in raw))
    t = len(rows)
    tdims, shifts = np.full((t, 2), -1, dtype=np.int64), np.zeros((t, 2))
    for k, (sub, off, _, _) in enumerate(rows):
        tdims[k, : len(sub)] = sub
        shifts[k, : len(off)] = off
    return CodeTiles(lo, hi, width, np.array(cells, dtype=np.int64), tdims, shifts,
                     np.array([b for _, _, _, b in rows], dtype=np.int64), np.array([r / norm for r in raw]), base)


@compiled
def active(tiles, state, out):
    """out[0, t] = the active feature of tiling t at ``state`` (clipped to each dimension's range)."""
    for t in range(len(tiles.base)):
        index, stride = 0, 1
        for j in range(2):
            i = tiles.dims[t, j]
            if i >= 0:
                cells = tiles.cells[i]
                x = min(max(state[i], tiles.lo[i]), tiles.hi[i])
                cell = int(math.floor((x - tiles.shift[t, j]) / tiles.width[i])) % cells
                if cell < 0:
                    cell += cells
                index += cell * stride
                stride *= cells
        out[0, t] = tiles.base[t] + index


def _cart_pole(tiles: int) -> tuple[Dimension, ...]:
    return (Dimension(True, True, 0.96, tiles, tiles), Dimension(True, False, 0.4, tiles, tiles),
            Dimension(True, True, 0.0836, tiles, tiles), Dimension(True, False, 0.275, tiles, tiles))


# the code's configurations: cart pole (x, x_dot, theta, theta_dot), mountain car (position + 1.2, velocity)
CODERS = {
    ("cartpole", "single"): _cart_pole(8),
    ("cartpole", "multi"): _cart_pole(10),
    ("mountaincar", "single"): (Dimension(False, True, 0.18, 10, 10), Dimension(True, True, 0.014, 10, 10)),
    ("mountaincar", "multi"): (Dimension(False, True, 0.18, 10, 16), Dimension(True, True, 0.014, 10, 16)),
}
