"""The thesis code's learners, written plainly in tests/reference/thesis_code.py, held to what we did
not write: std::mt19937 to the C++ standard's check value, the Gaussian actor's gradients to finite
differences of SciPy's log-densities, its variance and its samples to SciPy's distributions, and
the truncated trace to the accumulating-trace sum it stands for."""

import math

import numpy as np
import pytest
from scipy import stats

from tests.reference.thesis_code import GaussianActor, LinearTrace, Mt19937, trace_length


def test_the_generator_is_std_mt19937():
    rng = Mt19937(5489)  # std::mt19937's default seed: its 10,000th draw is 4123659995 ([rand.predef])
    draws = [rng.draw() for _ in range(10_000)]
    assert draws[0] == 3499211612 and draws[-1] == 4123659995
    a, b = Mt19937(7), Mt19937(7)
    r0, r1 = a.draw(), a.draw()
    assert b.uniform(-2.0, 3.0) == -2.0 + 5.0 * ((r0 + r1 * 2.0**32) / 2.0**64)
    assert 0.0 <= Mt19937(1).fraction() <= 1.0


def test_trace_lengths_are_the_codes():
    assert [trace_length(x) for x in (0, 0.5, 0.75, 0.875, 0.9375, 0.96875)] == [1, 5, 11, 23, 47, 95]


def test_the_truncated_trace_is_the_accumulating_sum_of_its_last_vectors():
    rng = np.random.default_rng(0)
    fw = [0.5, 0.3, 0.2]
    trace = LinearTrace(10, fw, decay=0.5)  # keeps 5
    pushed = []
    for _ in range(9):
        x, scale = list(rng.choice(10, 3, replace=False)), float(rng.normal())
        trace.push(x, scale)
        pushed.insert(0, (x, scale))
        before = trace.w.copy()
        trace.step(0.1)
        z = np.zeros(10)
        for k, (xs, s) in enumerate(pushed[:5]):
            for i, f in zip(xs, fw, strict=True):
                z[i] += 0.5**k * s * f
        assert trace.w == pytest.approx(before + 0.1 * z, abs=1e-14)


def actor(truncated: bool, mu: float, pref: float) -> GaussianActor:
    """One feature of weight 1, so the mean and the preference are the weights themselves."""
    a = GaussianActor(1, [1.0], -1.0, 1.0, 1 / 64, 1 / 2, 0.0, 1 / 8, 0.0, 0.01, truncated)
    a.mu.w[:], a.pref.w[:] = mu, pref
    return a


def log_density(truncated: bool, mu: float, pref: float, a: float) -> float:
    m, s, lo, hi = actor(truncated, mu, pref).distribution([0])
    return float(stats.truncnorm.logpdf(a, lo, hi, m, s) if truncated else stats.norm.logpdf(a, m, s))


@pytest.mark.parametrize("truncated", [True, False])
@pytest.mark.parametrize(("mu", "pref", "a"), [(0.2, -1.0, 0.5), (-0.7, 0.3, -0.95), (0.9, 1.5, -0.2),
                                               (0.0, -2.5, 0.01)])
def test_the_actors_gradients_are_the_log_densitys(truncated, mu, pref, a):
    d_mu, d_pref, variance = actor(truncated, mu, pref).gradients([0], a)
    h = 1e-6
    fd_mu = (log_density(truncated, mu + h, pref, a) - log_density(truncated, mu - h, pref, a)) / (2 * h)
    fd_pref = (log_density(truncated, mu, pref + h, a) - log_density(truncated, mu, pref - h, a)) / (2 * h)
    assert d_mu == pytest.approx(fd_mu, rel=1e-6, abs=1e-6)
    assert d_pref == pytest.approx(fd_pref, rel=1e-6, abs=1e-6)
    m, s, lo, hi = actor(truncated, mu, pref).distribution([0])
    assert variance == pytest.approx(stats.truncnorm.var(lo, hi, m, s) if truncated else s * s, rel=1e-9)


@pytest.mark.parametrize("truncated", [True, False])
def test_the_actors_samples_follow_its_distribution(truncated):
    a = actor(truncated, 0.6, 0.8)
    rng = Mt19937(3)
    samples = [a.act(rng, [0]) for _ in range(20_000)]
    m, s, lo, hi = a.distribution([0])
    cdf = stats.truncnorm(lo, hi, m, s).cdf if truncated else stats.norm(m, s).cdf
    assert stats.kstest(samples, cdf).pvalue > 1e-3
    if truncated:
        assert all(-1 <= x <= 1 for x in samples)
    assert math.isclose(m, 0.6)  # within the range: not clipped


def test_the_mean_is_clipped_three_sigma_beyond_the_range():
    m, s, _, _ = actor(False, 5.0, 0.0).distribution([0])
    assert m == pytest.approx(1.0 + 3 * s) and actor(False, -5.0, 0.0).distribution([0])[0] == pytest.approx(-1 - 3 * s)
