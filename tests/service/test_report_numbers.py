"""The report's own numbers against hand computations: the reward rate over the final 10 %
and the first goal from a learning curve, and the comparison table's p, Holm p and Hedges' g."""

import numpy as np
import pytest
from scipy import stats as sp

from service.analysis.report import SweepData, algorithm_comparison, deepest_dip, extra_measures


def curve_of(rewards: np.ndarray, points: int) -> list[float]:
    """What run_trial stores: the mean reward of all steps so far at evenly spaced steps."""
    steps = len(rewards)
    at = (np.arange(1, points + 1) * steps) // points
    return [float(rewards[:k].mean()) for k in at]


def sweep(key, env, steps, configs, curves=(), trials=()):
    spec = {"env": env, "algorithm": "ac", "steps": steps,
            "grid": {"alpha_w": [c["params"]["alpha_w"] for c in configs]}}
    return SweepData(key, 1, spec, configs, {"rows": []}, list(curves), list(trials))


def test_reward_rate_of_the_final_tenth_and_the_first_goal():
    steps = 1000
    # mountain car: -1 every step but the goals, at steps 350 and 990 (0-based), and none in between
    rewards = -np.ones(steps)
    rewards[[350, 990]] = 0.0
    configs = [{"config_id": 1, "params": {"alpha_w": 0.1}}]
    text = extra_measures(sweep("mc", "mountaincar", steps, configs,
                                [{"config_id": 1, "params": {"alpha_w": 0.1}, "mean": curve_of(rewards, 20)}]))
    row = text.splitlines()[-1]
    final_tenth = rewards[900:].mean()  # by hand: 99 steps of -1 and one goal in the last 100
    assert f"| {final_tenth:.4f} |" in row and final_tenth == pytest.approx(-0.99)
    assert "≤ 400" in row  # the first checkpoint (every 50 steps) after the goal at step 351 is step 400


def rewards_of(goals_per_stretch: list[int], stretch: int) -> np.ndarray:
    """Mountain car's rewards with that many goals in each stretch of ``stretch`` steps."""
    rewards = -np.ones(len(goals_per_stretch) * stretch)
    for i, n in enumerate(goals_per_stretch):
        rewards[i * stretch:i * stretch + n] = 0.0
    return rewards


def test_the_deepest_dip_is_the_fall_and_recovery_of_the_goals_per_stretch_by_hand():
    stretch = 100  # 20 stretches of 100 steps, a curve point every 25 steps
    # a rise, a fall to 2, a recovery to 30: the stretch at 2 has the best 40 before it and 30 after
    rising = [0, 5, 10, 20, 40, 12, 2, 9, 30, 30] + [25] * 10
    assert deepest_dip(curve_of(rewards_of(rising, stretch), 80), 20 * stretch) == pytest.approx((30 - 2, 600))
    # an agent that learns and then unlearns for good has no dip (nothing after recovers), nor one that only learns
    unlearning = [0, 10, 30, 40] + [40 - 2 * i for i in range(16)]
    assert deepest_dip(curve_of(rewards_of(unlearning, stretch), 80), 20 * stretch).depth == 0.0
    assert deepest_dip(curve_of(rewards_of(list(range(20)), stretch), 80), 20 * stretch) == (0.0, 0)
    with pytest.raises(ValueError, match="no 20 stretches"):
        deepest_dip(curve_of(rewards_of(rising, stretch), 10), 20 * stretch)


def test_the_comparison_table_is_scipy_holm_and_hedges_by_hand():
    rng = np.random.default_rng(5)
    a1, a2, b1, b2 = (rng.normal(m, 1.0, 12) for m in (0.0, 1.0, 0.3, 3.0))
    configs = [{"config_id": 1, "params": {"alpha_w": 0.1}}, {"config_id": 2, "params": {"alpha_w": 0.01}}]

    def trials(x, y):
        return [{"config_id": c, "seed": i, "status": "done", "total_return": float(v)}
                for c, s in ((1, x), (2, y)) for i, v in enumerate(s)]

    text = algorithm_comparison("t", [sweep("A", "cartpole", 10, configs, trials=trials(a1, a2)),
                                      sweep("B", "cartpole", 10, configs, trials=trials(b1, b2))], ["alpha_w"])
    rows = [line.split("|")[1:-1] for line in text.splitlines()[4:] if line.startswith("|")]
    assert [r[0].strip() for r in rows] == ["alpha_w=0.1", "alpha_w=0.01", "best: (0.01,) vs (0.01,)"]
    # by hand: each row's test, then Holm over the three, then Hedges' g
    pairs = [(a1, b1), (a2, b2), (a2, b2)]
    p = [sp.ttest_ind(x, y, equal_var=sp.levene(x, y).pvalue >= 0.05 if not all(
        sp.shapiro(z).pvalue > 0.05 for z in (x, y)) else sp.bartlett(x, y).pvalue >= 0.05).pvalue for x, y in pairs]
    order = np.argsort(p)
    holm = np.empty(3)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (3 - rank) * p[i]))
        holm[i] = running
    for r, (x, y), pi, hi in zip(rows, pairs, p, holm, strict=True):
        n1, n2 = len(x), len(y)
        pooled = np.sqrt(((n1 - 1) * x.var(ddof=1) + (n2 - 1) * y.var(ddof=1)) / (n1 + n2 - 2))
        g = (x.mean() - y.mean()) / pooled * (1 - 3 / (4 * (n1 + n2) - 9))
        assert (r[6].strip(), r[7].strip(), r[8].strip()) == (f"{pi:.3g}", f"{hi:.3g}", f"{g:.2f}")
        # P(A > B): the Mann-Whitney U over n1 n2, and the verdict of its interval
        u = sp.mannwhitneyu(x, y).statistic / (n1 * n2)
        assert r[10].strip().startswith(f"{u:.2f} [")
        low, high = (float(v) for v in r[10].split("[")[1].rstrip(" ]").split(","))
        assert r[11].strip() == ("A" if low > 0.5 else "B" if high < 0.5 else "same")
    assert [r[11].strip() for r in rows] == ["same", "B", "B"]  # b2 is 2 above a2, b1 close to a1
    last = text.splitlines()[-1]
    assert "over the 3 tests of this table" in last and "agrees with the t-test's (p < 0.05) at" in last
