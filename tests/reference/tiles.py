"""design §2 written out plainly, for the tests: subspaces, offsets, cells, weights."""

import itertools
import math

import numpy as np


def reference_tiles(state, variables, k, exponent=0.5, normalize=True):
    """(indices, weights) of the active features; variables = [(lo, hi, n), ...]."""
    d = len(variables)
    subspaces = [()] + [(i,) for i in range(d)] + list(itertools.combinations(range(d), 2))
    indices, raw = [], []
    base = 0
    for sub in subspaces:
        cells_per_var = [variables[i][2] + 1 for i in sub]
        block = math.prod(cells_per_var)  # cells in one tiling of this subspace
        tilings = list(itertools.product(range(k), repeat=len(sub)))
        for m, offs in enumerate(tilings):
            cell = 0
            for i, o, ncell in zip(sub, offs, cells_per_var, strict=True):
                lo, hi, n = variables[i]
                w = (hi - lo) / n
                x = min(max(state[i], lo), hi)
                c = min(max(math.floor((x - lo) / w + o / k), 0), n)
                cell = cell * ncell + c
            # the last variable's offset innermost, next to the tile of the neighbouring offset
            outer, inner = divmod(m, k)
            indices.append(base + outer * k * block + cell * k + inner)
            raw.append(len(tilings) ** -exponent)
        base += len(tilings) * block
    weights = np.array(raw) if normalize else np.ones(len(raw))
    if normalize:
        weights /= np.linalg.norm(weights)
    return np.array(indices), weights, base
