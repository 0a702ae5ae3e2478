"""The interval estimates against libraries we did not write: rliable (the IQM, the stratified
bootstrap, the probability of improvement, performance profiles), SciPy (BCa and percentile
intervals) and statsmodels (Holm and Benjamini–Hochberg).

rliable draws its resamples from NumPy's global generator (``np.random.choice``, whatever
``random_state`` it is given), so it cannot be handed our seed. It is held to us twice: exactly,
with its draws replaced by ours (the same resamples: every other step is rliable's and arch's
own), and statistically, with its own draws (the interval endpoints agree within their Monte
Carlo error).
"""

import json
import math
from collections.abc import Iterator

import numpy as np
import pytest
from rliable import library as rly
from rliable import metrics as rlm
from scipy import stats as sp
from statsmodels.stats.multitest import multipletests

from core import stats


def samples() -> Iterator[np.ndarray]:
    rng = np.random.default_rng(7)
    for n in (1, 2, 3, 4, 5, 7, 8, 30, 31, 100):
        yield rng.normal(-200, 40, n)
        yield -rng.integers(50, 60, n).astype(float)  # many ties
    yield rng.exponential(100, 30)
    yield np.full(30, -500.0)


SAMPLES = list(samples())


def our_draws(x: np.ndarray, reps: int, seed: int) -> np.ndarray:
    """The run indices our resampler draws, (reps, runs, tasks)."""
    rng = np.random.default_rng(seed)
    n, tasks = x.shape
    return np.stack([rng.integers(0, n, (reps, n)) for _ in range(tasks)], axis=-1)


def replay(monkeypatch: pytest.MonkeyPatch, *draws: np.ndarray) -> None:
    """rliable's np.random.choice answers with our draws: resample r of every input in turn."""
    calls = iter([d[r] for r in range(len(draws[0])) for d in draws])
    monkeypatch.setattr(np.random, "choice", lambda *args, **kwargs: next(calls))


@pytest.mark.parametrize("x", SAMPLES, ids=lambda x: f"n{len(x)}")
def test_iqm_equals_rliable(x):
    assert stats.iqm(x) == rlm.aggregate_iqm(x.reshape(-1, 1))
    assert stats.iqm(np.column_stack([x, x[::-1] + 1])) == rlm.aggregate_iqm(np.column_stack([x, x[::-1] + 1]))


@pytest.mark.parametrize("estimator", ["mean", "iqm"])
@pytest.mark.parametrize("tasks", [1, 3])
def test_stratified_interval_equals_rliable_on_the_same_draws(monkeypatch, estimator, tasks):
    rng = np.random.default_rng(tasks)
    x = rng.normal(-100, 30, (30, tasks)) * np.arange(1, tasks + 1)
    reps, seed = 500, 11
    ours = stats.bootstrap_interval(x, estimator, level=0.9, reps=reps, seed=seed)
    replay(monkeypatch, our_draws(x, reps, seed))
    func = {"mean": lambda s: np.array([rlm.aggregate_mean(s)]), "iqm": lambda s: np.array([rlm.aggregate_iqm(s)])}
    point, ci = rly.get_interval_estimates({"x": x}, func[estimator], reps=reps, confidence_interval_size=0.9)
    if estimator == "mean" and tasks > 1:  # rliable's mean of task means = the mean of all runs (equal runs)
        assert ours.estimate == pytest.approx(point["x"][0], rel=1e-14)
    else:
        assert ours.estimate == point["x"][0]
    assert (ours.low, ours.high) == pytest.approx((ci["x"][0, 0], ci["x"][1, 0]), rel=1e-13)


@pytest.mark.parametrize("estimator", ["mean", "iqm"])
def test_interval_agrees_with_rliable_own_draws(estimator):
    """rliable with its own generator: endpoints within a few Monte Carlo deviations of ours
    (at 20,000 resamples an endpoint's deviation is about 0.02 standard errors of the mean)."""
    x = np.random.default_rng(3).normal(-150, 50, 30)
    se = x.std(ddof=1) / math.sqrt(len(x))
    func = {"mean": lambda s: np.array([rlm.aggregate_mean(s)]), "iqm": lambda s: np.array([rlm.aggregate_iqm(s)])}
    np.random.seed(5)
    _, ci = rly.get_interval_estimates({"x": x.reshape(-1, 1)}, func[estimator], reps=20_000)
    ours = stats.bootstrap_interval(x, estimator, reps=20_000, seed=5)
    assert abs(ours.low - ci["x"][0, 0]) < 0.15 * se
    assert abs(ours.high - ci["x"][1, 0]) < 0.15 * se
    assert ours.high - ours.low > 2 * se  # a real interval, not a point


@pytest.mark.parametrize("estimator", ["mean", "iqm"])
@pytest.mark.parametrize("method", ["percentile", "bca"])
@pytest.mark.parametrize("x", [x for x in SAMPLES if len(x) >= 3 and np.ptp(x) > 0], ids=lambda x: f"n{len(x)}")
def test_intervals_equal_scipy_bootstrap(x, method, estimator):
    statistic = {"mean": np.mean, "iqm": lambda v, axis=-1: sp.trim_mean(v, 0.25, axis=axis)}[estimator]
    reps, seed = 999, 2
    ours = stats.bootstrap_interval(x, estimator, level=0.95, method=method, reps=reps, seed=seed)
    theirs = sp.bootstrap((x,), statistic, n_resamples=reps, method="BCa" if method == "bca" else "percentile",
                          rng=np.random.default_rng(seed), vectorized=True).confidence_interval
    if method == "bca" and not np.all(np.isfinite([theirs.low, theirs.high])):
        pytest.skip("BCa undefined here (see test_bca_undefined_falls_back)")
    assert (ours.low, ours.high) == pytest.approx((theirs.low, theirs.high), rel=1e-12)


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")  # SciPy's own 0/0
def test_bca_undefined_falls_back_to_percentile():
    x = np.array([1.0, 1.0, 1.0, 1.0, 9.0])  # IQM's jackknife: no spread, SciPy's BCa is NaN
    with pytest.warns(sp.DegenerateDataWarning):
        theirs = sp.bootstrap((x,), lambda v, axis=-1: sp.trim_mean(v, 0.25, axis=axis), method="BCa",
                              n_resamples=999, rng=np.random.default_rng(0)).confidence_interval
    assert math.isnan(theirs.low) or math.isnan(theirs.high)
    bca = stats.bootstrap_interval(x, "iqm", method="bca", reps=999, seed=0)
    assert bca == stats.bootstrap_interval(x, "iqm", method="percentile", reps=999, seed=0)


@pytest.mark.parametrize("i", range(0, len(SAMPLES) - 1, 2))
def test_probability_of_improvement_equals_rliable(i):
    x, y = SAMPLES[i], SAMPLES[i + 1][: max(1, len(SAMPLES[i + 1]) - 1)]
    ours = stats.probability_of_improvement(x, y)
    theirs = rlm.probability_of_improvement(x.reshape(-1, 1), y.reshape(-1, 1))
    assert ours == pytest.approx(theirs, rel=1e-14)
    both = stats.probability_of_improvement(np.column_stack([x, x]), np.column_stack([y[:1].repeat(len(y)), y]))
    assert both == pytest.approx(rlm.probability_of_improvement(np.column_stack([x, x]),
                                                                np.column_stack([y[:1].repeat(len(y)), y])))


def test_improvement_interval_equals_rliable_on_the_same_draws(monkeypatch):
    rng = np.random.default_rng(4)
    x, y = rng.normal(-100, 30, 30), rng.normal(-110, 30, 25)
    reps, seed = 400, 9
    ours = stats.improvement_interval(x, y, reps=reps, seed=seed)
    draws = np.random.default_rng(seed)
    dx, dy = draws.integers(0, 30, (reps, 30))[..., None], draws.integers(0, 25, (reps, 25))[..., None]
    replay(monkeypatch, dx, dy)
    point, ci = rly.get_interval_estimates(
        {"xy": [x.reshape(-1, 1), y.reshape(-1, 1)]},
        lambda a, b: np.array([rlm.probability_of_improvement(a, b)]), reps=reps)
    assert ours.estimate == pytest.approx(point["xy"][0], rel=1e-14)
    assert (ours.low, ours.high) == pytest.approx((ci["xy"][0, 0], ci["xy"][1, 0]), rel=1e-13)


def test_performance_profile_equals_rliable_on_the_same_draws(monkeypatch):
    x = np.random.default_rng(6).normal(-100, 30, (30, 2))
    taus = stats.thresholds([x], points=41)
    reps, seed = 300, 1
    ours = stats.performance_profile(x, taus, reps=reps, seed=seed)
    replay(monkeypatch, our_draws(x, reps, seed))
    point, ci = rly.create_performance_profile({"x": x}, taus, reps=reps)
    assert ours.fraction == pytest.approx(point["x"].tolist(), abs=0)
    assert ours.low == pytest.approx(ci["x"][0].tolist(), abs=1e-15)
    assert ours.high == pytest.approx(ci["x"][1].tolist(), abs=1e-15)
    assert ours.fraction[0] < 1 and ours.fraction[-1] == 0  # "above" the lowest score: all but the lowest


def p_families() -> Iterator[list[float]]:
    rng = np.random.default_rng(8)
    yield [0.01, 0.04, 0.03, 0.2]
    yield [0.05] * 6  # ties
    yield [0.0, 1.0, 0.5]
    yield [1e-12]
    for m in (2, 17, 51, 120):
        yield (rng.uniform(0, 0.1, m) ** rng.uniform(0.5, 3)).tolist()


@pytest.mark.parametrize("p", list(p_families()), ids=lambda p: f"m{len(p)}")
def test_adjustments_equal_statsmodels(p):
    assert stats.holm(p) == pytest.approx(multipletests(p, method="holm")[1].tolist(), rel=1e-14)
    assert stats.benjamini_hochberg(p) == pytest.approx(multipletests(p, method="fdr_bh")[1].tolist(), rel=1e-14)
    assert stats.holm([]) == stats.benjamini_hochberg([]) == []


def test_sensitivity_is_the_spread_of_the_best_per_value():
    rng = np.random.default_rng(2)
    low = [rng.normal(m, 10, 30) for m in (-100, -90)]  # the parameter's first value: best mean about -90
    high = [rng.normal(m, 10, 30) for m in (-300, -60)]  # its second: best about -60
    s = stats.sensitivity([low, high], reps=2000, seed=0)
    best = [max(np.mean(c) for c in g) for g in (low, high)]
    assert [v.estimate for v in s.values] == pytest.approx(best)
    assert s.spread.estimate == pytest.approx(best[1] - best[0])
    assert s.spread.low < s.spread.estimate < s.spread.high
    assert 15 < s.spread.low and s.spread.high < 45  # about 30 apart, each best known to ±2 × 10/√30
    flat = stats.sensitivity([low, [c + 0.0 for c in low]], reps=500, seed=0)
    assert flat.spread.estimate == 0 and flat.spread.high < 8  # no effect: an interval near 0
    assert stats.sensitivity([low, high], reps=500, seed=1) == stats.sensitivity([low, high], reps=500, seed=1)


def no_nan(value: object) -> None:
    json.dumps(value, default=vars, allow_nan=False)


@pytest.mark.parametrize("x", [np.array([]), np.array([3.0]), np.array([2.0, 2.0]), np.array([1.0, 5.0]),
                               np.full(30, -500.0)], ids=["empty", "one", "constant2", "two", "constant30"])
def test_degenerate_samples_have_defined_answers(x):
    for estimator in ("mean", "iqm"):
        for method in ("percentile", "bca"):
            ci = stats.bootstrap_interval(x, estimator, method=method, reps=200)
            no_nan(ci)
            if len(x) == 0:
                assert ci == stats.Interval(None, None, None)
            elif np.ptp(x) == 0:
                assert ci == stats.Interval(x[0], x[0], x[0])
            else:
                assert ci.low <= ci.estimate <= ci.high
    no_nan(stats.improvement_interval(x, np.array([2.0]), reps=200))
    no_nan(stats.performance_profile(x, stats.thresholds([x, np.array([2.0])]), reps=200))
    no_nan(stats.sensitivity([[x], [np.array([2.0])]], reps=200))
    assert stats.iqm(x) == (None if len(x) == 0 else rlm.aggregate_iqm(x))
    assert stats.probability_of_improvement(x, x) == (None if len(x) == 0 else 0.5)


def test_resampling_is_reproducible_and_seeded():
    x = np.random.default_rng(0).normal(size=30)
    assert stats.bootstrap_interval(x, seed=(0, 17)) == stats.bootstrap_interval(x, seed=(0, 17))
    assert stats.bootstrap_interval(x, seed=(0, 17)) != stats.bootstrap_interval(x, seed=(0, 18))
    with pytest.raises(ValueError, match="level"):
        stats.bootstrap_interval(x, level=1.0)


def test_sensitivity_never_takes_a_diverged_configuration_for_the_best():
    diverged = np.array([np.nan, 100.0, 100.0])
    result = stats.sensitivity([[np.array([1.0, 2.0, 3.0]), diverged], [np.array([5.0, 6.0, 7.0])]], reps=200)
    assert result.best == [0, 0] and result.values[0].estimate == pytest.approx(2.0)
    assert result.spread.estimate == pytest.approx(4.0) and result.spread.low is not None
    alone = stats.sensitivity([[diverged], [np.array([5.0, 6.0, 7.0])]], reps=200)
    assert alone.values[0].estimate is None and alone.spread.estimate is None


def test_a_missing_run_counts_as_diverged():
    result = stats.sensitivity([[np.array([None, 100.0], dtype=object), np.array([1.0, 2.0])]], reps=50)
    assert result.best == [1]
