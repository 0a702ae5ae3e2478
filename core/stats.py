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

Wherever SciPy gives a finite answer, that answer is the one returned.
"""

import math
import warnings
from collections.abc import Hashable, Mapping, Sequence
from dataclasses import dataclass
from itertools import combinations
from typing import TypeVar

import numpy as np
from scipy import stats

K = TypeVar("K", bound=Hashable)  # what names a sample: a configuration id, a setting


@dataclass(frozen=True)
class Summary:
    n: int
    mean: float | None
    sd: float | None
    se: float | None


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
    variance_test: str  # "bartlett" or "levene"
    variance_p: float
    equal_var: bool
    test: str  # "student" or "welch"
    p_value: float
    significant: bool


def summarize(values: Sequence[float] | np.ndarray) -> Summary:
    x = np.asarray(values, dtype=np.float64)
    n = len(x)
    if n == 0:
        return Summary(0, None, None, None)
    mean = float(np.mean(x))
    if n < 2:
        return Summary(n, mean, None, None)
    sd = float(np.std(x, ddof=1))
    return Summary(n, mean, sd, sd / math.sqrt(n))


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


def significance_table(
    samples: Mapping[K, Sequence[float] | np.ndarray], alpha: float = 0.05
) -> list[tuple[K, K, Comparison]]:
    """Every pair of samples (in the mapping's order), compared."""
    return [(ka, kb, compare(samples[ka], samples[kb], alpha)) for ka, kb in combinations(samples, 2)]


def best(samples: Mapping[K, Sequence[float] | np.ndarray]) -> K:
    """The key of the sample with the highest mean (thesis §4.2.3); the first on ties."""
    scored = [(k, m) for k, v in samples.items() if (m := summarize(v).mean) is not None]
    if not scored:
        raise ValueError("no sample has any values")
    return max(scored, key=lambda km: km[1])[0]


def hedges_g(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray) -> float | None:
    """Standardised mean difference with the small-sample correction (Hedges' g); None where
    undefined (a sample of fewer than two, or no spread in either)."""
    x, y = np.asarray(a, float), np.asarray(b, float)
    n1, n2 = len(x), len(y)
    if n1 < 2 or n2 < 2:
        return None
    pooled = math.sqrt(((n1 - 1) * x.var(ddof=1) + (n2 - 1) * y.var(ddof=1)) / (n1 + n2 - 2))
    if pooled == 0:
        return None
    correction = 1 - 3 / (4 * (n1 + n2) - 9)
    return float((x.mean() - y.mean()) / pooled * correction)


def holm(p_values: Sequence[float]) -> list[float]:
    """Holm's step-down adjustment of a family of p-values, in the input order (the family is
    what the caller passes: say which it is wherever an adjusted value is shown)."""
    order = sorted(range(len(p_values)), key=lambda i: p_values[i])
    adjusted = [0.0] * len(p_values)
    running = 0.0
    m = len(p_values)
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p_values[i]))
        adjusted[i] = running
    return adjusted


def curve_summary(curves: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The mean learning curve over runs (rows) and its standard error point by point;
    a standard error of 0 for fewer than two runs, and empty curves for none."""
    n = len(curves)
    if n == 0:
        return np.array([]), np.array([])
    mean = curves.mean(axis=0)
    se = curves.std(axis=0, ddof=1) / math.sqrt(n) if n > 1 else np.zeros_like(mean)
    return mean, se
