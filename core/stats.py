"""Statistics of design §6 (thesis §4.2.2) as pure functions over arrays.

Per configuration: n, mean, sample standard deviation and standard error of the
total returns (and of the event counts).  Between two configurations:

1. each sample is normal when Shapiro–Wilk gives p > alpha;
2. the variances are equal when Bartlett's test (both normal) or Levene's (else)
   gives p >= alpha;
3. Student's t-test when they are equal, else Welch's;
4. significant when p < alpha.

Answers where a test is undefined (never a NaN or an infinity):

- fewer than 3 values: Shapiro–Wilk is undefined, the sample is taken as not
  normal (``shapiro_p`` None), so Levene's test decides the variances;
- a constant sample of 3 or more is normal (SciPy: W = 1, p = 1);
- a variance test SciPy cannot compute (both samples constant, an empty sample,
  two single values): the variances are taken as equal (``variance_p`` 1);
- a t-test SciPy cannot compute (both samples constant, or a sample of one under
  Welch): p = 0 when both samples have at least two values, are constant and have
  different means (a difference without noise), else p = 1 (no evidence);
- summaries: ``mean`` None for no values, ``sd`` and ``se`` None for fewer than 2.

A run whose learning diverged has a non-finite total return (NaN; the database
stores it as none). It is a result, the algorithm's failure at that setting, not a
missing value, so it is neither dropped nor given a number:

- whatever averages returns is undefined for a sample with a diverged run: the
  mean, sd and se (None, with the count in ``diverged``), the t-test (``test``
  "diverged", its p-values None: the family of an adjustment is the tests that were
  defined), Hedges' g, the IQM and the bootstrap intervals of either;
- whatever only orders returns ranks a diverged run below every finite one, two
  diverged runs alike: the probability of improvement and performance profiles;
- a sample with a diverged run is never the best (``best``, ``sensitivity``).

Wherever SciPy gives a finite answer, that answer is the one returned.

Beyond the thesis (Agarwal et al., NeurIPS 2021; Patterson et al., JMLR 2024): the
interquartile mean, bootstrap confidence intervals over seeds (percentile and BCa),
the probability of improvement P(X > Y), performance profiles, a hyperparameter's
sensitivity, and Benjamini–Hochberg's adjustment beside Holm's. Every resampling
draws from a generator made of the caller's seed (``np.random.default_rng(seed)``),
so an answer is reproducible and, for one sample, draws exactly what
``scipy.stats.bootstrap`` draws with that generator. Their degenerate answers:
no values give None; a statistic that no resample can change (a constant sample, a
single value) has the interval [estimate, estimate]; where BCa is undefined (the
jackknife has no spread, or the estimate lies outside every resample) the percentile
interval is returned.
"""

import math
import warnings
from collections.abc import Callable, Hashable, Mapping, Sequence
from dataclasses import dataclass
from itertools import combinations
from typing import Any, Literal, TypeVar

import numpy as np
from scipy import special, stats

K = TypeVar("K", bound=Hashable)  # what names a sample: a configuration id, a setting
Seed = int | Sequence[int]  # what np.random.default_rng takes: 0, or (0, config_id)
Estimator = Literal["mean", "iqm"]
Method = Literal["percentile", "bca"]


@dataclass(frozen=True)
class Summary:
    n: int
    mean: float | None
    sd: float | None
    se: float | None
    diverged: int = 0  # runs with a non-finite value


@dataclass(frozen=True)
class Comparison:
    n_a: int
    n_b: int
    mean_a: float | None
    mean_b: float | None
    normal_a: bool
    normal_b: bool
    shapiro_p_a: float | None
    shapiro_p_b: float | None
    variance_test: str  # "bartlett", "levene", or "none" (a sample diverged)
    variance_p: float | None
    equal_var: bool
    test: str  # "student", "welch", or "diverged" (no test: a sample has a diverged run)
    p_value: float | None
    significant: bool


def diverged(values: Sequence[float] | np.ndarray) -> int:
    """How many of the runs diverged (a non-finite value; a missing one, None, is NaN)."""
    return int(np.count_nonzero(~np.isfinite(np.asarray(values, dtype=np.float64))))


def summarize(values: Sequence[float] | np.ndarray) -> Summary:
    x = np.asarray(values, dtype=np.float64)
    n = len(x)
    if n == 0:
        return Summary(0, None, None, None)
    if bad := diverged(x):
        return summary_of(n, None, None, bad)
    return summary_of(n, float(np.mean(x)), float(np.std(x, ddof=1)) if n >= 2 else None)


def summary_of(n: int, mean: float | None, sd: float | None, bad: int = 0) -> Summary:
    """The summary of n values with this mean and sd (``bad`` of them diverged): none for a
    diverged run, no sd or se below two values."""
    if bad:
        return Summary(n, None, None, None, bad)
    if n < 2 or sd is None:
        return Summary(n, mean, None, None)
    return Summary(n, mean, sd, sd / math.sqrt(n))


def summarize_runs(values: np.ndarray, starts: np.ndarray) -> list[Summary]:
    """``summarize`` of each run ``values[starts[i]:starts[i + 1]]`` (the last to the end),
    in one pass over the array: a sweep's ten thousand configurations are not ten thousand
    calls. Each run must be non-empty."""
    x = np.asarray(values, dtype=np.float64)
    starts = np.asarray(starts, dtype=np.intp)
    if len(starts) == 0:
        return []
    n = np.diff(np.append(starts, len(x)))
    bad = np.add.reduceat((~np.isfinite(x)).astype(np.int64), starts)
    clean = np.where(np.isfinite(x), x, 0.0)
    mean = np.add.reduceat(clean, starts) / n
    deviation = clean - np.repeat(mean, n)  # two passes, as np.std: no cancellation
    var = np.add.reduceat(deviation * deviation, starts) / np.maximum(n - 1, 1)
    return [summary_of(k, m, math.sqrt(v), b)
            for k, m, v, b in zip(n.tolist(), mean.tolist(), var.tolist(), bad.tolist(), strict=True)]


def _finite(p: float) -> bool:
    return bool(np.isfinite(p))


def normality(x: np.ndarray, alpha: float) -> tuple[bool, float | None]:
    """(normal, Shapiro–Wilk p) of a sample; see the module docstring for n < 3."""
    if len(x) < 3:
        return False, None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = float(stats.shapiro(x).pvalue)
    if not _finite(p):  # not seen with SciPy 1.17, kept for safety
        p = 1.0 if np.ptp(x) == 0 else 0.0
    return p > alpha, p


def _constant(x: np.ndarray) -> bool:
    return len(x) >= 2 and bool(np.ptp(x) == 0)


def compare(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray, alpha: float = 0.05) -> Comparison:
    """The thesis' pairwise test of two samples of total returns."""
    if not 0 < alpha < 1:
        raise ValueError("alpha must be in (0, 1)")
    x = np.asarray(a, dtype=np.float64)
    y = np.asarray(b, dtype=np.float64)
    if diverged(x) or diverged(y):
        return Comparison(len(x), len(y), summarize(x).mean, summarize(y).mean, False, False, None, None,
                          "none", None, False, "diverged", None, False)
    normal_a, p_a = normality(x, alpha)
    normal_b, p_b = normality(y, alpha)
    variance_test = "bartlett" if normal_a and normal_b else "levene"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if min(len(x), len(y)) == 0:
            variance_p = math.nan
        elif variance_test == "bartlett":
            variance_p = float(stats.bartlett(x, y).pvalue)
        else:
            variance_p = float(stats.levene(x, y).pvalue)
    if not _finite(variance_p):
        variance_p = 1.0 if (_constant(x) and _constant(y)) or min(len(x), len(y)) < 2 else 0.0
        # (SciPy gives NaN only for two constant samples, or samples too small to test)
    equal_var = variance_p >= alpha
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = float(stats.ttest_ind(x, y, equal_var=equal_var).pvalue) if len(x) and len(y) else math.nan
    if not _finite(p):
        differ = _constant(x) and _constant(y) and x[0] != y[0]
        p = 0.0 if differ else 1.0
    return Comparison(
        len(x), len(y), summarize(x).mean, summarize(y).mean, normal_a, normal_b, p_a, p_b,
        variance_test, variance_p, equal_var, "student" if equal_var else "welch", p, p < alpha,
    )


@dataclass(frozen=True)
class Contrast:
    estimate: float  # the weighted sum of the means
    se: float
    df: float | None  # Welch–Satterthwaite's; None without spread
    p_value: float  # two-sided


def contrast(samples: Sequence[Summary], weights: Sequence[float]) -> Contrast | None:
    """Welch's test that a weighted sum of independent means is zero, with Satterthwaite's
    degrees of freedom: whether the gap between two settings changes from one agent to another
    (weights 1, -1, -1, 1) is beyond noise. With two samples and weights 1, -1 it is Welch's
    t-test. None where a sample diverged or has fewer than two values; without spread in any
    sample, p is 0 for a non-zero sum and 1 for zero (as ``compare``)."""
    if len(samples) != len(weights) or not samples:
        raise ValueError("one weight for each sample")
    if any(s.mean is None or s.se is None or s.n < 2 for s in samples):
        return None
    estimate = math.fsum(w * s.mean for w, s in zip(weights, samples, strict=True))  # type: ignore[operator]
    parts = [(w * s.se) ** 2 for w, s in zip(weights, samples, strict=True)]  # type: ignore[operator]
    variance = math.fsum(parts)
    if variance == 0:
        return Contrast(estimate, 0.0, None, 0.0 if estimate != 0 else 1.0)
    df = variance ** 2 / math.fsum(v ** 2 / (s.n - 1) for v, s in zip(parts, samples, strict=True) if v)
    se = math.sqrt(variance)
    return Contrast(estimate, se, df, float(2 * stats.t.sf(abs(estimate) / se, df)))


def significance_table(
    samples: Mapping[K, Sequence[float] | np.ndarray], alpha: float = 0.05
) -> list[tuple[K, K, Comparison]]:
    """Every pair of samples (in the mapping's order), compared."""
    return [(ka, kb, compare(samples[ka], samples[kb], alpha)) for ka, kb in combinations(samples, 2)]


def best(samples: Mapping[K, Sequence[float] | np.ndarray]) -> K:
    """The key of the sample with the highest mean (thesis §4.2.3); the first on ties. A sample with
    a non-finite value (a run whose learning diverged) is never the best."""
    scored = [(k, m) for k, v in samples.items() if (m := summarize(v).mean) is not None]
    if not scored:
        raise ValueError("no sample has values with a finite mean")
    return max(scored, key=lambda km: km[1])[0]


def hedges_g(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray) -> float | None:
    """Standardised mean difference with the small-sample correction (Hedges' g); None where
    undefined (a sample of fewer than two, or no spread in either)."""
    x, y = np.asarray(a, float), np.asarray(b, float)
    n1, n2 = len(x), len(y)
    if n1 < 2 or n2 < 2 or diverged(x) or diverged(y):
        return None
    pooled = math.sqrt(((n1 - 1) * x.var(ddof=1) + (n2 - 1) * y.var(ddof=1)) / (n1 + n2 - 2))
    if pooled == 0:
        return None
    correction = 1 - 3 / (4 * (n1 + n2) - 9)
    return float((x.mean() - y.mean()) / pooled * correction)


def _defined(adjust: Callable[[list[float]], list[float]], p_values: Sequence[float | None]) -> list[float | None]:
    """``adjust`` over the p-values that are defined (the family), None where a test was not."""
    known = [(i, p) for i, p in enumerate(p_values) if p is not None]
    out: list[float | None] = [None] * len(p_values)
    for (i, _), q in zip(known, adjust([p for _, p in known]), strict=True):
        out[i] = q
    return out


def _holm(p_values: list[float]) -> list[float]:
    order = sorted(range(len(p_values)), key=lambda i: p_values[i])
    adjusted = [0.0] * len(p_values)
    running = 0.0
    m = len(p_values)
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p_values[i]))
        adjusted[i] = running
    return adjusted


def _benjamini_hochberg(p_values: list[float]) -> list[float]:
    m = len(p_values)
    order = sorted(range(m), key=lambda i: p_values[i], reverse=True)
    adjusted = [0.0] * m
    running = 1.0
    for back, i in enumerate(order):
        running = min(running, m / (m - back) * p_values[i])
        adjusted[i] = running
    return adjusted


def holm(p_values: Sequence[float | None]) -> list[float | None]:
    """Holm's step-down adjustment of a family of p-values, in the input order (the family is
    what the caller passes, less the tests that were not defined: say which it is wherever an
    adjusted value is shown)."""
    return _defined(_holm, p_values)


def benjamini_hochberg(p_values: Sequence[float | None]) -> list[float | None]:
    """Benjamini and Hochberg's step-up adjustment (the false discovery rate), in the input
    order: less strict than Holm's, which bounds the chance of any false positive."""
    return _defined(_benjamini_hochberg, p_values)


def curve_summary(curves: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The mean learning curve over runs (rows) and its standard error point by point;
    a standard error of 0 for fewer than two runs, and empty curves for none."""
    n = len(curves)
    if n == 0:
        return np.array([]), np.array([])
    mean = curves.mean(axis=0)
    se = curves.std(axis=0, ddof=1) / math.sqrt(n) if n > 1 else np.zeros_like(mean)
    return mean, se


# --- Interval estimates over seeds -------------------------------------------------------

@dataclass(frozen=True)
class Interval:
    estimate: float | None
    low: float | None
    high: float | None


@dataclass(frozen=True)
class Profile:
    """The fraction of runs scoring above each threshold, with its bootstrap band."""
    thresholds: list[float]
    fraction: list[float | None]
    low: list[float | None]
    high: list[float | None]


@dataclass(frozen=True)
class Sensitivity:
    """How much a result depends on one parameter: per value, the best configuration's
    estimate (the other parameters tuned) and which of its group that is, and the spread of
    those estimates across the values."""
    values: list[Interval]
    best: list[int | None]  # per value, the best configuration's place in its group (None: none ran)
    spread: Interval


@dataclass(frozen=True)
class ParameterSensitivity:
    name: str
    values: list[Any]
    groups: list[list[int]]  # per value, the places of the configurations that have it
    result: Sensitivity


def iqm(scores: Sequence[float] | np.ndarray) -> float | None:
    """The interquartile mean: the mean of the middle half (a quarter of the values cut at
    each end, rounded down, as SciPy's trim_mean and rliable cut them)."""
    x = np.asarray(scores, dtype=np.float64).ravel()
    return float(stats.trim_mean(x, 0.25)) if len(x) and not diverged(x) else None


def _iqm_along(x: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.asarray(stats.trim_mean(x, 0.25, axis=axis))


ESTIMATORS: dict[str, Callable[..., np.ndarray]] = {"mean": np.mean, "iqm": _iqm_along}


def _runs_by_tasks(scores: Sequence[float] | np.ndarray) -> np.ndarray:
    """Scores as a (runs × tasks) matrix: one sample is one task."""
    x = np.asarray(scores, dtype=np.float64)
    return x.reshape(-1, 1) if x.ndim == 1 else x


def _resample(x: np.ndarray, reps: int, rng: np.random.Generator) -> np.ndarray:
    """(reps, runs × tasks) resamples, runs drawn with replacement within each task (stratified);
    for one task exactly scipy.stats.bootstrap's draw with the same generator."""
    n, tasks = x.shape
    columns = [x[rng.integers(0, n, (reps, n)), j] for j in range(tasks)]
    return np.concatenate(columns, axis=1)


def bootstrap_distribution(scores: Sequence[float] | np.ndarray, estimator: Estimator = "mean",
                           reps: int = 2000, seed: Seed = 0) -> np.ndarray:
    """The estimator over ``reps`` stratified resamples of the runs (empty for no values)."""
    x = _runs_by_tasks(scores)
    if x.size == 0:
        return np.empty(0)
    return ESTIMATORS[estimator](_resample(x, reps, np.random.default_rng(seed)), axis=-1)


def _tails(level: float) -> tuple[float, float]:
    """The quantiles that bound a two-sided interval of confidence ``level``."""
    if not 0 < level < 1:
        raise ValueError("level must be in (0, 1)")
    return (1 - level) / 2, (1 + level) / 2


def _quantiles(values: np.ndarray, lower: float, upper: float) -> tuple[float, float]:
    low, high = np.quantile(values, [lower, upper])
    return float(low), float(high)


def _bca_levels(x: np.ndarray, estimate: float, boot: np.ndarray, estimator: Estimator,
                level: float) -> tuple[float, float] | None:
    """BCa's two quantile levels (Efron and Tibshirani 14.3, as SciPy computes them), None where
    they are undefined."""
    z0 = special.ndtri((np.count_nonzero(boot < estimate) + np.count_nonzero(boot <= estimate)) / (2 * len(boot)))
    leave_one_out = ~np.eye(len(x), dtype=bool)
    jack = ESTIMATORS[estimator](np.broadcast_to(x, (len(x), len(x)))[leave_one_out].reshape(len(x), -1), axis=-1)
    u = jack.mean() - jack
    spread = np.sum(u**2)
    if spread == 0 or not np.isfinite(z0):
        return None
    a = np.sum(u**3) / (6 * spread**1.5)
    z = special.ndtri(_tails(level)[0])
    levels = [special.ndtr(z0 + (z0 + q) / (1 - a * (z0 + q))) for q in (z, -z)]
    return (float(levels[0]), float(levels[1])) if np.all(np.isfinite(levels)) else None


def bootstrap_interval(scores: Sequence[float] | np.ndarray, estimator: Estimator = "mean", level: float = 0.95,
                       method: Method = "percentile", reps: int = 2000, seed: Seed = 0) -> Interval:
    """The estimator over the runs (all tasks together) and its bootstrap confidence interval:
    the stratified percentile interval (rliable's) or BCa (one task only)."""
    levels = _tails(level)
    x = _runs_by_tasks(scores)
    if x.size == 0 or diverged(x.ravel()):
        return Interval(None, None, None)
    estimate = float(ESTIMATORS[estimator](x.ravel()))
    boot = bootstrap_distribution(x, estimator, reps, seed)
    if np.ptp(boot) == 0:
        return Interval(estimate, estimate, estimate)
    if method == "bca":
        if x.shape[1] != 1:
            raise ValueError("BCa is defined here for one task's runs")
        levels = _bca_levels(x[:, 0], estimate, boot, estimator, level) or levels
    return Interval(estimate, *_quantiles(boot, *levels))


def _ranked(x: np.ndarray) -> np.ndarray:
    """The runs as they order: a diverged run below every finite one, diverged runs alike."""
    return np.where(np.isfinite(x), x, -np.inf)


def _improvement(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """P(X > Y) + P(X = Y) / 2 over the last two axes' runs (…, runs, tasks), tasks averaged
    (``x`` and ``y`` already ``_ranked``)."""
    gt = (x[..., :, None, :] > y[..., None, :, :]).mean(axis=(-3, -2))
    eq = (x[..., :, None, :] == y[..., None, :, :]).mean(axis=(-3, -2))
    return np.asarray((gt + eq / 2).mean(axis=-1))


def probability_of_improvement(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray) -> float | None:
    """P(X > Y), ties counted half (the Mann–Whitney U over nx·ny), averaged over tasks: the
    chance that a run of X beats a run of Y; None when either has no runs."""
    a, b = _ranked(_runs_by_tasks(x)), _ranked(_runs_by_tasks(y))
    if a.size == 0 or b.size == 0:
        return None
    return float(_improvement(a, b))


def improvement_interval(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, level: float = 0.95,
                         reps: int = 2000, seed: Seed = 0) -> Interval:
    """P(X > Y) and its percentile interval, X's and Y's runs resampled independently."""
    a, b = _ranked(_runs_by_tasks(x)), _ranked(_runs_by_tasks(y))
    if a.size == 0 or b.size == 0:
        return Interval(None, None, None)
    rng = np.random.default_rng(seed)
    estimate = float(_improvement(a, b))
    ra = _resample(a, reps, rng).reshape(reps, a.shape[1], -1).transpose(0, 2, 1)
    rb = _resample(b, reps, rng).reshape(reps, b.shape[1], -1).transpose(0, 2, 1)
    boot = _improvement(ra, rb)
    return Interval(estimate, *_quantiles(boot, *_tails(level)))


def thresholds(samples: Sequence[np.ndarray], points: int = 101) -> list[float]:
    """Evenly spaced thresholds from the lowest finite score to the highest of all the samples."""
    values = [np.asarray(s, dtype=np.float64).ravel() for s in samples]
    values = [v[np.isfinite(v)] for v in values]
    values = [v for v in values if len(v)]
    if not values:
        return []
    lo, hi = min(float(v.min()) for v in values), max(float(v.max()) for v in values)
    return [lo] if lo == hi else np.linspace(lo, hi, points).tolist()


def performance_profile(scores: Sequence[float] | np.ndarray, taus: Sequence[float], level: float = 0.95,
                        reps: int = 2000, seed: Seed = 0) -> Profile:
    """The fraction of runs scoring above each threshold (rliable's run-score distribution; a
    diverged run is above none), with its stratified percentile band."""
    x = _runs_by_tasks(scores)
    t = np.asarray(taus, dtype=np.float64)
    if x.size == 0:
        nothing: list[float | None] = [None] * len(t)
        return Profile(t.tolist(), nothing, nothing, nothing)
    fraction = (x.ravel()[:, None] > t).mean(axis=0)
    boot = (_resample(x, reps, np.random.default_rng(seed))[:, :, None] > t).mean(axis=1)
    low, high = np.quantile(boot, _tails(level), axis=0)
    return Profile(t.tolist(), fraction.tolist(), low.tolist(), high.tolist())


def _best_of(configs: Sequence[np.ndarray], estimator: Estimator, reps: int,
             rng: np.random.Generator) -> tuple[int, float, np.ndarray] | None:
    """The best configuration's place and estimate (the first on ties), and the best of them in
    each resample (None if none ran); a configuration with a non-finite run is never the best."""
    ran = [(i, x) for i, c in enumerate(configs) if (x := _runs_by_tasks(c)).size and not diverged(x.ravel())]
    if not ran:  # none ran, or every one has a run whose learning diverged
        return None
    estimates = [float(ESTIMATORS[estimator](c.ravel())) for _, c in ran]
    top = int(np.argmax(estimates))
    boots = [ESTIMATORS[estimator](_resample(c, reps, rng), axis=-1) for _, c in ran]
    return ran[top][0], estimates[top], np.max(boots, axis=0)


def sensitivity(groups: Sequence[Sequence[np.ndarray]], estimator: Estimator = "mean", level: float = 0.95,
                reps: int = 2000, seed: Seed = 0) -> Sensitivity:
    """A parameter's effect: for each of its values (a group of the configurations that have it),
    the best configuration's estimate, and max − min of those across the values; intervals by
    resampling every configuration's runs, the best chosen again in every resample (a spread
    needs two values that ran)."""
    levels = _tails(level)
    rng = np.random.default_rng(seed)
    bests = [_best_of(configs, estimator, reps, rng) for configs in groups]
    values = [Interval(b[1], *_quantiles(b[2], *levels)) if b else Interval(None, None, None) for b in bests]
    places = [b[0] if b else None for b in bests]
    known = [b for b in bests if b]
    if len(known) < 2:
        return Sensitivity(values, places, Interval(None, None, None))
    boots = np.array([boot for _, _, boot in known])
    spread = max(e for _, e, _ in known) - min(e for _, e, _ in known)
    return Sensitivity(values, places, Interval(spread, *_quantiles(boots.max(axis=0) - boots.min(axis=0), *levels)))


def parameter_sensitivity(params: Sequence[Mapping[str, Any]], samples: Sequence[np.ndarray],
                          estimator: Estimator = "mean", level: float = 0.95, reps: int = 2000,
                          seed: Sequence[int] = (0,)) -> list[ParameterSensitivity]:
    """``sensitivity`` of every parameter with more than one value among configurations
    ``params`` (whose runs are ``samples``), in the order of the names, its values in the order
    they first appear; each resampled from ``(*seed, the name's place among all the names)``,
    so that a parameter's answer does not depend on which others vary."""
    names = sorted({name for p in params for name in p})
    out = []
    for place, name in enumerate(names):
        values: list[Any] = []
        for p in params:
            if p.get(name) not in values:
                values.append(p.get(name))
        if len(values) < 2:
            continue
        groups = [[i for i, p in enumerate(params) if p.get(name) == v] for v in values]
        result = sensitivity([[samples[i] for i in g] for g in groups], estimator, level, reps, seed=(*seed, place))
        out.append(ParameterSensitivity(name, values, groups, result))
    return out
