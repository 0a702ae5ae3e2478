"""The actor's math: gradients against finite differences, samplers against their distributions."""

import math

import numpy as np
import pytest
from scipy import special, stats

from core.policy import (
    actor_sigma,
    clipped_mean,
    log_policy_gradient,
    ndtri,
    normal_cdf,
    sample_action,
    sampling_variance,
    truncated_standard_normal,
)

WIDTH = 1.0
LO, HI = 0.0, 1.0


def log_pi(a, mu_pre, s_pre, truncated):
    """log density of the sample a (a_raw when clipped) under the actor, via SciPy."""
    sigma = actor_sigma(s_pre, WIDTH)
    mu_c = clipped_mean(mu_pre, sigma, LO, HI)
    if truncated:
        return stats.truncnorm.logpdf(a, (LO - mu_c) / sigma, (HI - mu_c) / sigma, loc=mu_c, scale=sigma)
    return stats.norm.logpdf(a, loc=mu_c, scale=sigma)


@pytest.mark.parametrize("truncated", [False, True])
@pytest.mark.parametrize(
    ("mu_pre", "s_pre", "a"),
    [(0.5, -0.13, 0.3), (0.9, 1.5, 0.95), (1.1, -2.0, 0.99), (-0.3, 0.7, 0.01), (0.1, 3.0, 0.6)],
)
def test_log_policy_gradient_equals_finite_differences(truncated, mu_pre, s_pre, a):
    sigma = actor_sigma(s_pre, WIDTH)
    mu_c = clipped_mean(mu_pre, sigma, LO, HI)
    g_mu, g_s = log_policy_gradient(a, mu_c, sigma, LO, HI, WIDTH, truncated)
    h = 1e-6
    fd_mu = (log_pi(a, mu_pre + h, s_pre, truncated) - log_pi(a, mu_pre - h, s_pre, truncated)) / (2 * h)
    fd_s = (log_pi(a, mu_pre, s_pre + h, truncated) - log_pi(a, mu_pre, s_pre - h, truncated)) / (2 * h)
    assert g_mu == pytest.approx(fd_mu, rel=1e-6, abs=1e-8)
    assert g_s == pytest.approx(fd_s, rel=1e-6, abs=1e-8)


def test_mean_clip_passes_the_gradient_through():
    # beyond lo - 3 sigma the density no longer moves with mu; design §3 passes the gradient anyway
    sigma = actor_sigma(0.0, WIDTH)
    g_mu, _ = log_policy_gradient(0.2, clipped_mean(-5.0, sigma, LO, HI), sigma, LO, HI, WIDTH, False)
    assert g_mu == pytest.approx((0.2 - (LO - 3 * sigma)) / sigma**2)


def softmax_log_prob(prefs, d):
    return prefs[d] - special.logsumexp(prefs)


def test_softmax_gradient_equals_finite_differences():
    # the type level's gradient of design §3: (1[d = D] - pi(d)) per preference
    rng = np.random.default_rng(0)
    prefs = rng.normal(size=3)
    probs = np.exp(prefs - special.logsumexp(prefs))
    for chosen in range(3):
        for d in range(3):
            h = 1e-6
            up, down = prefs.copy(), prefs.copy()
            up[d] += h
            down[d] -= h
            fd = (softmax_log_prob(up, chosen) - softmax_log_prob(down, chosen)) / (2 * h)
            assert (d == chosen) - probs[d] == pytest.approx(fd, abs=1e-8)


def test_sigma_range_and_initial_value():
    assert actor_sigma(-50.0, 2.0) == pytest.approx(2.0 / 64)
    assert actor_sigma(50.0, 2.0) == pytest.approx(2.0 / 4)
    assert actor_sigma(-2 * math.atanh(1 / 15), 2.0) == pytest.approx(2.0 / 8)


def test_ndtri_equals_scipy():
    p = np.concatenate([10.0 ** -np.arange(1, 300, 7.3), np.linspace(1e-6, 1 - 1e-6, 2001),
                        1 - 10.0 ** -np.arange(1, 16, 0.5)])
    ours = np.array([ndtri(x) for x in p])
    np.testing.assert_allclose(ours, special.ndtri(p), rtol=1e-14, atol=1e-14)
    x = np.linspace(-35, 8, 500)  # beyond -37.5 Phi is subnormal
    np.testing.assert_allclose([normal_cdf(v) for v in x], special.ndtr(x), rtol=1e-12, atol=0)


@pytest.mark.parametrize(
    ("a", "b"),
    [(-1.0, 1.0), (-3.0, 61.0), (-67.0, -3.0), (2.5, 3.0), (8.0, 9.5), (-12.0, -10.0), (-0.2, 25.0)],
)
def test_truncated_sampler_passes_ks(a, b):
    rng = np.random.default_rng(42)
    samples = np.array([truncated_standard_normal(a, b, u) for u in rng.random(20_000)])
    assert np.all((samples >= a) & (samples <= b))
    assert stats.kstest(samples, stats.truncnorm(a, b).cdf).pvalue > 0.01


def test_truncated_sampler_is_the_inverse_cdf():
    u = np.linspace(0.001, 0.999, 99)
    for a, b in [(-67.0, -3.0), (2.9, 60.0), (-1.0, 0.5)]:
        ours = [truncated_standard_normal(a, b, x) for x in u]
        np.testing.assert_allclose(ours, stats.truncnorm.ppf(u, a, b), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("mu", [-0.2, 0.5, 1.3])
def test_clipped_sampler_passes_ks(mu):
    rng = np.random.default_rng(7)
    sigma = 0.2
    raw = np.array([sample_action(mu, sigma, LO, HI, False, u)[0] for u in rng.random(20_000)])
    assert stats.kstest(raw, stats.norm(mu, sigma).cdf).pvalue > 0.01
    taken = np.array([sample_action(mu, sigma, LO, HI, False, u)[1] for u in rng.random(2000)])
    assert taken.min() >= LO and taken.max() <= HI


@pytest.mark.parametrize(("mu_c", "sigma"), [(0.5, 0.125), (1.75, 0.25), (-0.7, 0.25), (0.98, 1 / 64)])
def test_truncated_variance_equals_scipy(mu_c, sigma):
    ours = sampling_variance(mu_c, sigma, LO, HI, True)
    a, b = (LO - mu_c) / sigma, (HI - mu_c) / sigma
    assert ours == pytest.approx(stats.truncnorm.var(a, b, loc=mu_c, scale=sigma), rel=1e-9)
    assert sampling_variance(mu_c, sigma, LO, HI, False) == sigma**2
