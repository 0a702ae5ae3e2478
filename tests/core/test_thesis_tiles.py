"""The thesis code's tile coder, written plainly in tests/reference/thesis_code.py, gives what the
thesis' C++ tile coder (Shariff's ``tile_coder.cpp``, compiled and run on these states) gave:
active and total feature counts, the tilings' weights, and the active indices themselves."""

import math

import pytest

from tests.reference.thesis_code import CARTPOLE_MULTI, CARTPOLE_SINGLE, MOUNTAINCAR_MULTI, MOUNTAINCAR_SINGLE

# (coder, state, active, total, first 12 indices, last 3, their sum, weights bias / 1-D / 2-D, sum of weights)
RAN = [
    (MOUNTAINCAR_MULTI, (0.6, 0.0), 289, 59_649, [0, 4, 15, 26, 37, 48, 59, 69, 80, 91, 102, 113],
     [59178, 59409, 59640], 7_731_602, (0.5, 0.125, 0.03125), 12.5),
    (MOUNTAINCAR_SINGLE, (0.6, 0.0), 121, 23_421, [0, 4, 15, 26, 37, 47, 58, 69, 80, 91, 102, 111],
     None, 1_198_354, (0.5, 0.15811, 0.05), 8.662),
    (CARTPOLE_MULTI, (0.01, -0.02, 0.03, -0.04), 641, 252_921, [0, 1, 42, 63, 84, 105, 126, 147, 168, 189, 210, 230],
     [252080, 252500, 252899], 76_845_039, (0.30151, 0.09535, 0.03015), 22.206),
    (CARTPOLE_SINGLE, (0.01, -0.02, 0.03, -0.04), 417, 105_041, [0, 1, 34, 51, 68, 85, 102, 119, 136, 152, 168, 184],
     None, 20_518_935, (0.30151, 0.10660, 0.03769), 18.185),
]


@pytest.mark.parametrize(("coder", "state", "active", "total", "first", "last", "index_sum", "weights", "weight_sum"),
                         RAN, ids=["mc-multi", "mc-single", "cp-multi", "cp-single"])
def test_the_tile_coder_gives_what_the_thesis_code_gave(coder, state, active, total, first, last, index_sum, weights,
                                                        weight_sum):
    idx = coder.active(state)
    assert (len(idx), coder.total()) == (active, total)
    assert idx[:12] == first and sum(idx) == index_sum
    if last:
        assert idx[-3:] == last
    w = coder.weights()
    by_kind = (w[0], w[1], w[-1])  # the bias, a 1-D tiling, a 2-D tiling
    assert by_kind == pytest.approx(weights, abs=1e-5)
    assert sum(w) == pytest.approx(weight_sum, abs=1e-3) and math.fsum(x * x for x in w) == pytest.approx(1.0)
    assert all(0 <= i < total for i in idx) and len(set(idx)) == active  # one feature per tiling, all distinct


def test_a_signed_unbounded_dimension_aliases_its_most_negative_cell_onto_its_last():
    # cart pole's x_dot (signed, unbounded: 2n cells): just above -4 it shares tiles with about +3.6..4
    x_dot_only = [k for k, (subspace, _, _) in enumerate(CARTPOLE_MULTI.tilings()) if subspace == (1,)]
    low, high, middle = (CARTPOLE_MULTI.active((0.0, v, 0.0, 0.0)) for v in (-4.0 + 1e-9, 3.9, 0.0))
    # offset o > 0 puts -4 + eps in cell -11, i.e. cell 9 of 20: 3.9's cell where o * 0.04 <= 0.3
    assert sum(low[k] == high[k] for k in x_dot_only) == 7
    assert sum(middle[k] == high[k] for k in x_dot_only) == 0
