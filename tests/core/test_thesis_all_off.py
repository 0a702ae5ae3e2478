"""With every switch off, the thesis code's CATV is the correct CATV: statistically, not bit for
bit. What is left between them is arithmetic and randomness, not behaviour: the code's streams
are std::mt19937 (the correct agents' NumPy's PCG64), its tile coder numbers the same tilings in
another order, its traces sum in another order, and its mountain car keeps the position shifted
by +1.2. So the test compares the total returns of 20 to 30 seeds with Welch's t-test (SciPy),
and asks of the same test that it tells the code as it is (every switch on) from the correct
agent, so that it could fail."""

import numpy as np
import pytest
from scipy import stats

from core import run_trial
from core.thesis_code import SWITCHES

PARAMS = {"cartpole": dict(alpha_w=0.1, alpha_theta=0.01, lambda_w=0.9375, lambda_theta=0.75, alpha_r=0.05,
                           epsilon=0.1, truncated=False),
          "mountaincar": dict(alpha_w=0.1, alpha_theta=0.01, lambda_w=0.9375, lambda_theta=0.75, alpha_r=0.0005,
                              epsilon=0.1, truncated=False)}
# long enough for cart pole to learn to fail less, and for mountain car's goals to begin
RUNS = {"cartpole": (3000, 30), "mountaincar": (5000, 20)}


def totals(env: str, algorithm: str, params: dict) -> np.ndarray:
    steps, seeds = RUNS[env]
    return np.array([run_trial(env, algorithm, params, steps, seed, 10).total_return for seed in range(seeds)])


@pytest.mark.parametrize("env", ["cartpole", "mountaincar"])
def test_every_switch_off_is_the_correct_catv_and_the_code_is_not(env):
    p = PARAMS[env]
    off = {**p, **{name: False for name in SWITCHES["thesis_catv"]}}
    if env == "mountaincar":
        off["fixed_start"] = False  # not a switch: the start the code meant, as the correct agents start
    correct = totals(env, "catv", p)
    assert stats.ttest_ind(totals(env, "thesis_catv", off), correct, equal_var=False).pvalue > 1e-3
    assert stats.ttest_ind(totals(env, "thesis_catv", p), correct, equal_var=False).pvalue < 1e-4
