"""The statistics against SciPy called directly, on random and degenerate samples."""

import json
import math

import numpy as np
import pytest
from scipy import stats as sp

from core.stats import (
    best,
    compare,
    contrast,
    curve_summary,
    hedges_g,
    holm,
    significance_table,
    summarize,
    summarize_runs,
)


def scipy_choice(a, b, alpha=0.05):
    """The thesis' procedure, spelled out with SciPy."""
    normal = [len(x) >= 3 and sp.shapiro(x).pvalue > alpha for x in (a, b)]
    var_p = (sp.bartlett(a, b) if all(normal) else sp.levene(a, b)).pvalue
    equal = var_p >= alpha
    return normal, var_p, equal, sp.ttest_ind(a, b, equal_var=equal).pvalue


def samples():
    rng = np.random.default_rng(0)
    for _ in range(60):
        n_a, n_b = rng.integers(3, 40, size=2)
        kind = rng.integers(3)
        if kind == 0:
            yield rng.normal(0, 1, n_a), rng.normal(rng.uniform(-1, 1), rng.uniform(0.2, 5), n_b)
        elif kind == 1:
            yield rng.exponential(2, n_a), rng.normal(2, 1, n_b)
        else:
            yield -rng.integers(0, 400, n_a).astype(float), -rng.integers(100, 300, n_b).astype(float)


@pytest.mark.parametrize(("a", "b"), list(samples()))
def test_compare_equals_scipy(a, b):
    c = compare(a, b)
    normal, var_p, equal, p = scipy_choice(a, b)
    assert [c.normal_a, c.normal_b] == normal
    assert c.shapiro_p_a == sp.shapiro(a).pvalue
    assert c.variance_test == ("bartlett" if all(normal) else "levene")
    assert c.variance_p == var_p
    assert c.equal_var == equal and c.test == ("student" if equal else "welch")
    assert c.p_value == p
    assert c.significant == (p < 0.05)
    assert c.mean_a == np.mean(a)


def test_every_branch_is_exercised():
    tests = {(c.variance_test, c.test) for c in (compare(a, b) for a, b in samples())}
    assert tests == {("bartlett", "student"), ("bartlett", "welch"), ("levene", "student"), ("levene", "welch")}


def test_summary_equals_numpy():
    x = np.array([-3.0, -7.0, -1.0, -12.0])
    s = summarize(x)
    assert (s.n, s.mean) == (4, -5.75)
    assert s.sd == pytest.approx(np.std(x, ddof=1), rel=1e-15)
    assert s.se == pytest.approx(sp.sem(x), rel=1e-15)


def test_summary_degenerate():
    assert summarize([]) == summarize(np.array([]))
    assert summarize([]).mean is None
    one = summarize([4.0])
    assert (one.mean, one.sd, one.se) == (4.0, None, None)
    assert summarize([2.0, 2.0]).sd == 0.0


def test_summaries_of_runs_equal_each_summary():
    """``summarize_runs`` (a sweep's configurations in one pass) is ``summarize`` of each run:
    runs of one, constant runs, diverged runs (NaN, +-inf) and returns around -1e6 with a small
    spread, where a sum of squares would cancel."""
    rng = np.random.default_rng(5)
    runs = [rng.normal(-1e6, 3.0, 30), np.array([4.0]), np.array([2.0, 2.0]), rng.normal(0, 1, 100),
            np.array([1.0, np.nan, 3.0]), np.array([np.inf]), np.array([-np.inf, 2.0]), rng.integers(0, 9, 7) * 1.0]
    starts = np.cumsum([0] + [len(r) for r in runs[:-1]])
    got = summarize_runs(np.concatenate(runs), starts)
    for run, g in zip(runs, got, strict=True):
        want = summarize(run)
        assert (g.n, g.diverged) == (want.n, want.diverged)
        for a, b in ((g.mean, want.mean), (g.sd, want.sd), (g.se, want.se)):
            assert (a is None) == (b is None)
            if a is not None:
                assert a == pytest.approx(b, rel=1e-12, abs=1e-12)
    assert got[0].se == pytest.approx(sp.sem(runs[0]), rel=1e-9)
    assert summarize_runs(np.empty(0), np.empty(0, dtype=int)) == []


def no_nan(c):
    for v in vars(c).values():
        if isinstance(v, float):
            assert math.isfinite(v)
    json.dumps(vars(c), allow_nan=False)


DEGENERATE = [
    ([5.0] * 10, [5.0] * 10, 1.0, False),  # identical constants
    ([5.0] * 10, [6.0] * 10, 0.0, True),  # distinct constants: a difference without noise
    ([0.0] * 30, list(np.linspace(-3, 3, 30)), None, None),  # constant vs spread: SciPy decides
    ([1.0, 2.0], [3.0, 5.0], None, None),  # n < 3: Levene and SciPy's t-test
    ([1.0], [1.0, 2.0, 3.0], None, None),  # one value: Levene and Student still defined
    ([1.0], [2.0], 1.0, False),  # a single value each: no evidence
    ([], [1.0, 2.0, 3.0], 1.0, False),
]


@pytest.mark.parametrize(("a", "b", "p", "significant"), DEGENERATE)
def test_degenerate_samples_have_defined_answers(a, b, p, significant):
    c = compare(a, b)
    no_nan(c)
    if p is None:  # SciPy gives a finite answer: it is the one used
        with np.errstate(all="ignore"):
            assert c.p_value == sp.ttest_ind(a, b, equal_var=c.equal_var).pvalue
            variance_test = sp.bartlett if c.variance_test == "bartlett" else sp.levene
            assert c.variance_p == variance_test(a, b).pvalue
    else:
        assert (c.p_value, c.significant) == (p, significant)


def test_constant_sample_is_normal_like_scipy():
    c = compare([3.0] * 5, [1.0, 2.0, 4.0, 3.0, 5.0])
    assert c.normal_a and c.shapiro_p_a == 1.0


def test_table_and_best():
    rng = np.random.default_rng(1)
    data = {f"c{i}": rng.normal(i, 1, 10) for i in range(4)}
    rows = significance_table(data, alpha=0.01)
    assert [(a, b) for a, b, _ in rows] == [("c0", "c1"), ("c0", "c2"), ("c0", "c3"),
                                             ("c1", "c2"), ("c1", "c3"), ("c2", "c3")]
    for a, b, c in rows:
        assert c.p_value == compare(data[a], data[b], 0.01).p_value
        assert c.significant == (c.p_value < 0.01)
    assert best(data) == "c3"
    with pytest.raises(ValueError):
        compare([1.0, 2.0], [3.0, 4.0], alpha=1.5)


def test_hedges_g_is_the_textbook_one():
    a, b = [1.0, 2.0, 3.0, 4.0], [2.0, 4.0, 6.0, 8.0]
    pooled = np.sqrt((3 * np.var(a, ddof=1) + 3 * np.var(b, ddof=1)) / 6)
    assert hedges_g(a, b) == pytest.approx((np.mean(a) - np.mean(b)) / pooled * (1 - 3 / (4 * 8 - 9)))
    assert hedges_g([1.0], [2.0, 3.0]) is None and hedges_g([1.0, 1.0], [2.0, 2.0]) is None


@pytest.mark.parametrize(("a", "b"), list(samples())[:20])
def test_a_contrast_of_two_means_is_welchs_t_test(a, b):
    c = contrast([summarize(a), summarize(b)], [1, -1])
    assert c.p_value == pytest.approx(sp.ttest_ind(a, b, equal_var=False).pvalue, rel=1e-9)
    assert c.estimate == pytest.approx(a.mean() - b.mean())


def test_a_contrast_of_four_means_is_calibrated_under_its_null():
    """Small samples of unequal spread whose gaps are equal: the p-values are uniform (a normal
    approximation in place of Satterthwaite's t is rejected here)."""
    rng = np.random.default_rng(1)
    sizes, spreads, weights = (3, 6, 3, 8), (1.0, 4.0, 0.5, 2.0), (1, -1, -1, 1)
    ps = [contrast([summarize(rng.normal(3.0, s, n)) for n, s in zip(sizes, spreads, strict=True)], weights).p_value
          for _ in range(4000)]
    assert sp.kstest(ps, "uniform").pvalue > 0.01


def test_a_contrast_without_a_defined_spread():
    one, diverged = summarize([1.0]), summarize([1.0, math.nan, 2.0])
    ok = summarize([1.0, 2.0, 3.0])
    assert contrast([ok, one], [1, -1]) is None and contrast([ok, diverged], [1, -1]) is None
    flat_a, flat_b = summarize([2.0, 2.0]), summarize([5.0, 5.0, 5.0])
    assert contrast([flat_a, flat_b], [1, -1]).p_value == 0.0
    assert contrast([flat_a, flat_a], [1, -1]).p_value == 1.0
    with pytest.raises(ValueError, match="one weight"):
        contrast([ok], [1, -1])


def test_holm_by_hand():
    # sorted 0.01, 0.03, 0.04 -> 3 * 0.01, max(0.03, 2 * 0.03), max(0.06, 1 * 0.04), in the input order
    assert holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert holm([0.5, 0.6]) == pytest.approx([1.0, 1.0]) and holm([]) == []


def test_curve_summary_is_the_mean_and_scipys_standard_error_point_by_point():
    runs = np.random.default_rng(3).normal(size=(7, 20))
    mean, se = curve_summary(runs)
    np.testing.assert_allclose(mean, runs.mean(axis=0), rtol=1e-14)
    np.testing.assert_allclose(se, sp.sem(runs, axis=0), rtol=1e-12)
    one_mean, one_se = curve_summary(runs[:1])
    assert (one_mean == runs[0]).all() and (one_se == 0).all()
    assert [len(x) for x in curve_summary(np.zeros((0, 20)))] == [0, 0]


def test_a_sample_with_a_diverged_run_is_never_the_best():
    assert best({"a": [1.0, 2.0], "b": [float("nan"), 50.0], "c": [float("-inf"), 60.0]}) == "a"
    with pytest.raises(ValueError, match="finite"):
        best({"b": [float("nan"), 5.0]})
