"""A run whose learning diverged (a non-finite total return) is a result, not a missing value:
whatever averages returns is undefined for its sample, whatever orders them ranks it below every
finite run. Held to SciPy, statsmodels and rliable on the same samples with the diverged runs
replaced by a number below every finite one (which is what ranking them lowest means)."""

import math

import numpy as np
import pytest
from rliable import metrics as rlm
from scipy import stats as sp
from statsmodels.stats.multitest import multipletests

from core import stats

NAN, INF = float("nan"), float("inf")


def with_diverged(seed: int, n: int, bad: int, value: float = NAN) -> np.ndarray:
    rng = np.random.default_rng(seed)
    x = rng.normal(-100, 20, n)
    x[rng.choice(n, bad, replace=False)] = value
    return x


def lowest(*samples: np.ndarray) -> list[np.ndarray]:
    """The samples with each diverged run replaced by one number below every finite run."""
    finite = np.concatenate([s[np.isfinite(s)] for s in samples])
    floor = float(finite.min()) - 1.0 if finite.size else 0.0
    return [np.where(np.isfinite(s), s, floor) for s in samples]


def test_a_summary_counts_diverged_runs_and_has_no_mean():
    s = stats.summarize([1.0, NAN, 3.0, -INF])
    assert (s.n, s.mean, s.sd, s.se, s.diverged) == (4, None, None, None, 2)
    assert stats.summarize([1.0, 3.0]).diverged == 0
    assert stats.diverged([1.0, NAN, INF, -INF, 0.0]) == 3


@pytest.mark.parametrize("value", [NAN, INF, -INF])
def test_a_sample_with_a_diverged_run_has_no_t_test(value):
    a, b = with_diverged(1, 30, 3, value), with_diverged(2, 30, 0)
    for x, y in ((a, b), (b, a), (a, a)):
        c = stats.compare(x, y)
        assert (c.test, c.p_value, c.significant, c.variance_test, c.variance_p) == ("diverged", None, False,
                                                                                      "none", None)
        assert (c.n_a, c.n_b) == (len(x), len(y))
    assert stats.compare(b, b).test in ("student", "welch")  # the finite samples are still tested
    assert stats.hedges_g(a, b) is None


def test_averages_are_undefined_for_a_sample_with_a_diverged_run():
    x = with_diverged(3, 30, 1)
    assert stats.iqm(x) is None
    for estimator in ("mean", "iqm"):
        for method in ("percentile", "bca"):
            assert stats.bootstrap_interval(x, estimator, method=method) == stats.Interval(None, None, None)


@pytest.mark.parametrize(("bad_a", "bad_b"), [(0, 0), (3, 0), (0, 5), (4, 7), (30, 2), (30, 25)])
def test_probability_of_improvement_ranks_a_diverged_run_lowest_like_mann_whitney(bad_a, bad_b):
    a, b = with_diverged(4, 30, bad_a), with_diverged(5, 25, bad_b, -INF)
    la, lb = lowest(a, b)
    u = sp.mannwhitneyu(la, lb, alternative="two-sided").statistic
    assert stats.probability_of_improvement(a, b) == pytest.approx(u / (len(a) * len(b)), abs=1e-15)
    assert stats.probability_of_improvement(a, b) == pytest.approx(
        rlm.probability_of_improvement(la[:, None], lb[:, None]), abs=1e-15)
    i = stats.improvement_interval(a, b, reps=500, seed=0)
    assert i.low is not None and i.high is not None and 0 <= i.low <= i.estimate <= i.high <= 1  # type: ignore[operator]
    assert i == stats.improvement_interval(la, lb, reps=500, seed=0)


def test_two_diverged_runs_tie():
    assert stats.probability_of_improvement([NAN, NAN], [-INF]) == 0.5
    assert stats.probability_of_improvement([NAN], [-1e300]) == 0.0


def test_a_performance_profile_counts_a_diverged_run_above_no_threshold():
    x = with_diverged(6, 30, 6)
    taus = stats.thresholds([x, with_diverged(7, 30, 0)])
    assert all(math.isfinite(t) for t in taus) and taus[0] == pytest.approx(
        min(np.nanmin(x), np.min(with_diverged(7, 30, 0))))
    p = stats.performance_profile(x, taus, reps=500, seed=1)
    floor = lowest(x)[0]
    assert p.fraction == pytest.approx([float(np.mean(floor > t)) for t in taus])
    assert p.fraction[0] <= 24 / 30  # the 6 diverged runs are above even the lowest threshold of none
    assert p == stats.performance_profile(floor, taus, reps=500, seed=1)


def test_adjustments_are_over_the_defined_tests_only():
    p = [0.01, None, 0.04, 0.03, None, 0.2]
    known = [q for q in p if q is not None]
    for ours, method in ((stats.holm, "holm"), (stats.benjamini_hochberg, "fdr_bh")):
        adjusted = ours(p)
        assert [q is None for q in adjusted] == [q is None for q in p]
        assert [q for q in adjusted if q is not None] == pytest.approx(multipletests(known, method=method)[1])
    assert stats.holm([None, None]) == [None, None]


def test_a_parameter_whose_every_value_diverged_somewhere_has_no_spread():
    fine, bad = with_diverged(8, 30, 0), with_diverged(9, 30, 2)
    s = stats.sensitivity([[bad], [bad, fine]], reps=200)
    assert s.best == [None, 1] and s.values[0].estimate is None
    assert s.spread == stats.Interval(None, None, None)
