"""The Gaussian actor of design §3: spread, mean clip, sampling, log-policy gradients.

Random numbers come in as uniforms so that every sampler is a plain function of
its inputs (one uniform per action, by the inverse CDF) and a reference
implementation fed the same uniforms gets the same actions.
"""

import math

from numba import njit

SQRT2 = math.sqrt(2.0)
SQRT2PI = math.sqrt(2.0 * math.pi)


@njit(cache=True)
def normal_pdf(x):
    return math.exp(-0.5 * x * x) / SQRT2PI


@njit(cache=True)
def normal_cdf(x):
    return 0.5 * math.erfc(-x / SQRT2)


@njit(cache=True)
def normal_sf(x):
    """1 - Phi(x), accurate far in the upper tail."""
    return 0.5 * math.erfc(x / SQRT2)


# Acklam's rational approximation of the inverse normal CDF (relative error
# 1.15e-9), refined by one Halley step on erfc to full double precision.
_A = (-3.969683028665376e01, 2.209460984245205e02, -2.759285104469687e02,
      1.383577518672690e02, -3.066479806614716e01, 2.506628277459239e00)
_B = (-5.447609879822406e01, 1.615858368580409e02, -1.556989798598866e02,
      6.680131188771972e01, -1.328068155288572e01)
_C = (-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e00,
      -2.549732539343734e00, 4.374664141464968e00, 2.938163982698783e00)
_D = (7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e00,
      3.754408661907416e00)
_P_LOW = 0.02425


@njit(cache=True)
def _tail(q):
    return (((((_C[0] * q + _C[1]) * q + _C[2]) * q + _C[3]) * q + _C[4]) * q + _C[5]) / (
        (((_D[0] * q + _D[1]) * q + _D[2]) * q + _D[3]) * q + 1.0
    )


@njit(cache=True)
def ndtri(p):
    """The inverse of the standard normal CDF for p in (0, 1)."""
    if p <= 0.0:
        return -math.inf
    if p >= 1.0:
        return math.inf
    # the lower half, where the tail keeps precision; 1 - p is exact for p >= 1/2
    upper = p > 0.5
    q = 1.0 - p if upper else p
    if q < _P_LOW:
        x = _tail(math.sqrt(-2.0 * math.log(q)))
    else:
        h = q - 0.5
        r = h * h
        x = (((((_A[0] * r + _A[1]) * r + _A[2]) * r + _A[3]) * r + _A[4]) * r + _A[5]) * h / (
            ((((_B[0] * r + _B[1]) * r + _B[2]) * r + _B[3]) * r + _B[4]) * r + 1.0
        )
    e = normal_cdf(x) - q
    u = e * SQRT2PI * math.exp(0.5 * x * x)
    x = x - u / (1.0 + 0.5 * x * u)
    return -x if upper else x


@njit(cache=True)
def truncated_mass(a, b):
    """Phi(b) - Phi(a), computed on the side of the tail that keeps precision."""
    if a + b > 0.0:
        return normal_sf(a) - normal_sf(b)
    return normal_cdf(b) - normal_cdf(a)


@njit(cache=True)
def truncated_standard_normal(a, b, u):
    """The standard normal truncated to [a, b] at quantile u in [0, 1) (inverse CDF)."""
    if a + b > 0.0:
        sa = normal_sf(a)
        t = -ndtri(sa - u * (sa - normal_sf(b)))
    else:
        ca = normal_cdf(a)
        t = ndtri(ca + u * (normal_cdf(b) - ca))
    return min(max(t, a), b)


@njit(cache=True)
def actor_sigma(s_sigma, width):
    """sigma = sigma_min + (sigma_max - sigma_min) (1 + tanh(s/2)) / 2, sigma in [W/64, W/4]."""
    lo = width / 64.0
    hi = width / 4.0
    return lo + (hi - lo) * (1.0 + math.tanh(0.5 * s_sigma)) * 0.5


def initial_sigma_preference() -> float:
    """The s_sigma that makes sigma = W/8 (thesis §4.2.1): tanh(s/2) = -1/15."""
    return -2.0 * math.atanh(1.0 / 15.0)


@njit(cache=True)
def clipped_mean(mu, sigma, lo, hi):
    return min(max(mu, lo - 3.0 * sigma), hi + 3.0 * sigma)


@njit(cache=True)
def truncation_terms(mu_c, sigma, lo, hi):
    """(g_mu, g_s) of design §3 for the normal truncated to [lo, hi]."""
    a = (lo - mu_c) / sigma
    b = (hi - mu_c) / sigma
    z = truncated_mass(a, b)
    pa = normal_pdf(a)
    pb = normal_pdf(b)
    return (pb - pa) / z, (b * pb - a * pa) / z


@njit(cache=True)
def sampling_variance(mu_c, sigma, lo, hi, truncated):
    """Var of the actor's sampling distribution: sigma^2, or the truncated normal's."""
    if not truncated:
        return sigma * sigma
    g_mu, g_s = truncation_terms(mu_c, sigma, lo, hi)
    return sigma * sigma * (1.0 - g_s - g_mu * g_mu)


@njit(cache=True)
def sample_action(mu_c, sigma, lo, hi, truncated, u):
    """(a, action): the sample the gradient uses and the action taken, for u in (0, 1)."""
    if truncated:
        a = mu_c + sigma * truncated_standard_normal((lo - mu_c) / sigma, (hi - mu_c) / sigma, u)
        a = min(max(a, lo), hi)
        return a, a
    a_raw = mu_c + sigma * ndtri(u)
    return a_raw, min(max(a_raw, lo), hi)


@njit(cache=True)
def log_policy_gradient(a, mu_c, sigma, lo, hi, width, truncated):
    """(d log pi / d mu, d log pi / d s_sigma) at sample a (a_raw when clipped)."""
    z = (a - mu_c) / sigma
    g_mu = 0.0
    g_s = 0.0
    if truncated:
        g_mu, g_s = truncation_terms(mu_c, sigma, lo, hi)
    s_min = width / 64.0
    s_max = width / 4.0
    dsigma = (sigma - s_min) * (1.0 - (sigma - s_min) / (s_max - s_min))
    return (z + g_mu) / sigma, (z * z - 1.0 + g_s) / sigma * dsigma
