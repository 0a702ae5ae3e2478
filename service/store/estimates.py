"""Interval estimates of a sweep's configurations (design §6): bootstrap confidence intervals,
the probability of improvement, performance profiles and each parameter's sensitivity.

Every resampling is seeded by what it describes (a configuration's id; two ids; the sweep's),
so an answer is the same however often, and in whatever company, it is asked for.
"""

from dataclasses import asdict
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from core import stats
from service.errors import Unprocessable
from service.store.results import ConfigSamples, chosen_samples, summarize, sweep_samples

SEED = 0  # the first element of every resampling seed; the rest names what is resampled


def _interval(i: stats.Interval) -> dict[str, float | None]:
    return asdict(i)


def check_size(n_configs: int, max_configs: int, sweep_id: int, what: str, loc: list[str]) -> None:
    """A 422 for a whole-sweep interval answer past ``max_configs`` (each is thousands of resamples)."""
    if n_configs > max_configs:
        raise Unprocessable(
            f"sweep {sweep_id} has {n_configs:,} configurations: {what} is computed for sweeps of up to "
            f"{max_configs:,} (MLSWEEP_MAX_TABLE_CONFIGS); /improvement and /profile?configs= answer for chosen ones",
            [{"loc": loc, "msg": f"more than {max_configs:,} configurations", "type": "too_large"}])


def summaries(*, session: Session, sweep_id: int, estimator: stats.Estimator, level: float, method: stats.Method,
              reps: int, max_configs: int) -> list[dict[str, Any]]:
    """The sweep's summaries (``results.summaries``), each with its bootstrap interval: of the
    mean or the IQM of its total returns."""
    samples = sweep_samples(session=session, sweep_id=sweep_id)
    check_size(len(samples), max_configs, sweep_id, "an interval per configuration", ["query", "ci"])
    rows = summarize(samples)
    for row, s in zip(rows, samples, strict=True):
        row["ci"] = _interval(stats.bootstrap_interval(s.returns, estimator, level, method, reps,
                                                       seed=(SEED, s.config_id)))
    return rows


def improvement_between(x: ConfigSamples, y: ConfigSamples, *, level: float, reps: int) -> dict[str, Any]:
    """P(a run of configuration x beats one of y), with its bootstrap interval."""
    i = stats.improvement_interval(x.returns, y.returns, level, reps, seed=(SEED, x.config_id, y.config_id))
    return {"a": x.config_id, "b": y.config_id, "n_a": len(x.returns), "n_b": len(y.returns), "level": level,
            "probability": i.estimate, "low": i.low, "high": i.high}


def improvement(*, session: Session, sweep_id: int, a: int, b: int, level: float, reps: int) -> dict[str, Any]:
    samples = {s.config_id: s for s in chosen_samples(sweep_samples(session=session, sweep_id=sweep_id), (a, b),
                                                      sweep_id)}
    return improvement_between(samples[a], samples[b], level=level, reps=reps)


def _thresholds(chosen: list[ConfigSamples], points: int, low: float | None, high: float | None) -> list[float]:
    """``points`` thresholds from ``low`` to ``high``; an end not given is the lowest (highest)
    return among ``chosen``."""
    auto = stats.thresholds([s.returns for s in chosen], points)
    lo = low if low is not None else (auto[0] if auto else high)
    hi = high if high is not None else (auto[-1] if auto else low)
    if lo is None or hi is None:
        return []
    if lo > hi:
        raise Unprocessable(f"low ({lo}) is above high ({hi})",
                            [{"loc": ["query", "low"], "msg": "must not exceed high", "type": "spec.relation"}])
    return [lo] if lo == hi else np.linspace(lo, hi, points).tolist()


def profiles(chosen: list[ConfigSamples], *, level: float, reps: int, points: int,
             low: float | None = None, high: float | None = None) -> dict[str, Any]:
    """The performance profiles of ``chosen`` over one set of thresholds."""
    taus = _thresholds(chosen, points, low, high)
    out = []
    for s in chosen:
        p = stats.performance_profile(s.returns, taus, level, reps, seed=(SEED, s.config_id))
        out.append({"config_id": s.config_id, "params": s.params, "n": len(s.returns), "fraction": p.fraction,
                    "low": p.low, "high": p.high})
    return {"level": level, "thresholds": taus, "profiles": out}


def sweep_profiles(*, session: Session, sweep_id: int, configs: tuple[int, ...], level: float, reps: int,
                   points: int, low: float | None, high: float | None) -> dict[str, Any]:
    chosen = chosen_samples(sweep_samples(session=session, sweep_id=sweep_id), configs, sweep_id)
    return profiles(chosen, level=level, reps=reps, points=points, low=low, high=high)


def sensitivity(*, session: Session, sweep_id: int, estimator: stats.Estimator, level: float, reps: int,
                max_configs: int) -> dict[str, Any]:
    """For each swept parameter (one with more than one value among the configurations): per
    value, the best configuration having it, and the spread of those bests (Patterson et al.)."""
    samples = sweep_samples(session=session, sweep_id=sweep_id)
    check_size(len(samples), max_configs, sweep_id, "the sensitivity summary", ["path", "sweep_id"])
    parameters = []
    for p in stats.parameter_sensitivity([s.params for s in samples], [s.returns for s in samples], estimator,
                                         level, reps, seed=(SEED, *sorted(s.config_id for s in samples))):
        rows = [{"value": value, "config_id": None if best is None else samples[group[best]].config_id,
                 **_interval(interval)}
                for value, group, best, interval in zip(p.values, p.groups, p.result.best, p.result.values,
                                                        strict=True)]
        parameters.append({"name": p.name, "values": rows, "spread": _interval(p.result.spread)})
    return {"estimator": estimator, "level": level, "parameters": parameters}


def best_against_best(samples_a: list[ConfigSamples], samples_b: list[ConfigSamples], *, level: float, reps: int,
                      points: int) -> dict[str, Any]:
    """The best configuration of each of two sweeps (by mean): the probability that one beats the
    other, and their performance profiles over one set of thresholds; None of either if a sweep
    has no done trial."""
    bests = []
    for samples in (samples_a, samples_b):
        ran = {s.config_id: s for s in samples if len(s.returns)}
        bests.append(ran[stats.best({k: s.returns for k, s in ran.items()})] if ran else None)
    x, y = bests
    if x is None or y is None:
        return {"best_improvement": None, "profiles": None}
    return {"best_improvement": improvement_between(x, y, level=level, reps=reps),
            "profiles": profiles([x, y], level=level, reps=reps, points=points)}
