"""What the thesis' own C++ code computes, written out plainly for the tests (issue #19): first
its tile coder (Shariff's, the same on both of its branches), as ``docs/design.md`` §13
describes it. The agents that use it follow here, reference first, before any kernel.

A dimension of the tile coder is (signed, bounded, width, tiles, offsets). A state is clipped to
[lo, hi] with ``hi = width * tiles - 1e-8`` and ``lo = -hi`` if signed else 0; a dimension has
``tiles * (2 if signed else 1) + (1 if bounded else 0)`` cells. For each subspace size in
``subspaces`` every combination of that many dimensions (lexicographic) is a subspace with the
product of its dimensions' offsets as tilings (every offset vector, the last dimension changing
fastest; offset ``width * o / offsets``); a tiling's features are its subspace's cells, numbered
with the first dimension changing fastest, after every earlier tiling's. A tiling of a subspace
with T tilings weighs ``T ** -exponent``, the active weights normalised to unit length.
"""

import itertools
import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Dimension:
    signed: bool
    bounded: bool
    width: float
    tiles: int
    offsets: int

    @property
    def cells(self) -> int:
        return self.tiles * (2 if self.signed else 1) + (1 if self.bounded else 0)

    def clip(self, x: float) -> float:
        hi = self.width * self.tiles - 1e-8
        return min(max(x, -hi if self.signed else 0.0), hi)


@dataclass(frozen=True)
class TileCoder:
    dims: tuple[Dimension, ...]
    subspaces: tuple[int, ...] = (0, 1, 2)
    exponent: float = 0.5

    def tilings(self) -> list[tuple[tuple[int, ...], tuple[int, ...], int]]:
        """Every tiling in order: (its subspace's dimensions, its offset vector, its subspace's tilings)."""
        out = []
        for d in self.subspaces:
            for subspace in itertools.combinations(range(len(self.dims)), d):
                count = math.prod(self.dims[i].offsets for i in subspace)
                for offsets in itertools.product(*(range(self.dims[i].offsets) for i in subspace)):
                    out.append((subspace, offsets, count))
        return out

    def total(self) -> int:
        return sum(math.prod(self.dims[i].cells for i in s) for s, _, _ in self.tilings())

    def weights(self) -> list[float]:
        """The weight of each tiling's active feature (unit L2 norm over the tilings)."""
        raw = [count ** -self.exponent for _, _, count in self.tilings()]
        norm = math.sqrt(sum(r * r for r in raw))
        return [r / norm for r in raw]

    def active(self, state: tuple[float, ...]) -> list[int]:
        """The active feature of each tiling, in the tilings' order."""
        x = [dim.clip(v) for dim, v in zip(self.dims, state, strict=True)]
        out, base = [], 0
        for subspace, offsets, _ in self.tilings():
            index, stride = 0, 1
            for i, o in zip(subspace, offsets, strict=True):
                dim = self.dims[i]
                cell = math.floor((x[i] - dim.width * o / dim.offsets) / dim.width) % dim.cells
                index += cell * stride
                stride *= dim.cells
            out.append(base + index)
            base += stride
        return out


# the code's configurations (design §13): cart pole (x, x_dot, theta, theta_dot) and
# mountain car (position shifted by +1.2, velocity)
CARTPOLE_SINGLE = TileCoder((Dimension(True, True, 0.96, 8, 8), Dimension(True, False, 0.4, 8, 8),
                             Dimension(True, True, 0.0836, 8, 8), Dimension(True, False, 0.275, 8, 8)))
CARTPOLE_MULTI = TileCoder((Dimension(True, True, 0.96, 10, 10), Dimension(True, False, 0.4, 10, 10),
                            Dimension(True, True, 0.0836, 10, 10), Dimension(True, False, 0.275, 10, 10)))
MOUNTAINCAR_SINGLE = TileCoder((Dimension(False, True, 0.18, 10, 10), Dimension(True, True, 0.014, 10, 10)))
MOUNTAINCAR_MULTI = TileCoder((Dimension(False, True, 0.18, 10, 16), Dimension(True, True, 0.014, 10, 16)))
