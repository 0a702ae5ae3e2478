"""The reproduction report: the thesis' tables, significance summaries, figures and
algorithm comparisons, written from the sweeps' answers (a running service's, or the
store's in this process).

Beyond the thesis' own analysis each comparison carries Hedges' g, a Holm-adjusted
p-value (over the tests of its own table), the probability of improvement P(A > B) with
its bootstrap interval and the reading of that interval beside the t-test's, and the
performance profiles of the compared algorithms' best configurations; each configuration
its bootstrap intervals (of the mean and of the interquartile mean), the reward rate over
the final 10 % of steps and (mountain car) the step by which the first goal was reached.
"""

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple, Protocol

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from core import stats  # noqa: E402
from core.thesis_code import THESIS_LABELS  # noqa: E402


class Source(Protocol):
    """Where a sweep's answers come from: a running service (``service.client.Client``) or
    the store in this process (``service.cli.local.LocalService``), in the API's shapes."""

    def sweep(self, sweep_id: int) -> dict[str, Any]: ...
    def results(self, sweep_id: int) -> list[dict[str, Any]]: ...
    def significance(self, sweep_id: int, alpha: float = 0.05) -> dict[str, Any]: ...
    def curves(self, sweep_id: int) -> list[dict[str, Any]]: ...
    def trials(self, sweep_id: int) -> list[dict[str, Any]]: ...


@dataclass
class SweepData:
    key: str  # the spec file's id, e.g. "cp-trace"
    sweep_id: int
    spec: dict[str, Any]
    configs: list[dict[str, Any]]  # /results
    significance: dict[str, Any]  # /significance
    curves: list[dict[str, Any]]  # /curves
    trials: list[dict[str, Any]]  # /trials
    # each done trial's curve by trial id, where the source gives them (the committed databases read in
    # process do, for the findings; a report over HTTP does not need them)
    trial_curves: dict[int, np.ndarray] = field(default_factory=dict)


def fetch(client: Source, key: str, sweep_id: int, alpha: float = 0.05) -> SweepData:
    sweep = client.sweep(sweep_id)
    return SweepData(key, sweep_id, sweep["spec"], client.results(sweep_id), client.significance(sweep_id, alpha),
                     client.curves(sweep_id), client.trials(sweep_id))


def grid_axes(spec: dict[str, Any]) -> list[tuple[str, list[Any]]]:
    return [(name, list(values)) for name, values in spec.get("grid", {}).items()]


DIVERGED = "diverged"  # a cell of a configuration with a run whose learning diverged (a NaN return)


def _fmt(mean: float | None, se: float | None) -> str:
    if mean is None:
        return "-"
    return f"{mean:.1f} ± {se:.1f}" if se is not None else f"{mean:.1f}"


def _diverged(c: dict[str, Any]) -> str | None:
    """The cell of a configuration with diverged runs (none if it has none)."""
    return f"{DIVERGED} ({c['diverged']} of {c['n']})" if c.get("diverged") else None


def _value(v: Any) -> str:
    return f"{v:g}" if isinstance(v, float | int) and not isinstance(v, bool) else str(v)


def _label(params: dict[str, Any], names: Sequence[str]) -> str:
    return ", ".join(f"{n}={_value(params[n])}" for n in names)


LEVEL = 0.95  # of every interval in the report
REPS = 2000  # resamples of the seeds behind each (as the service's default)


def grid_table(data: SweepData, cell: Callable[[dict[str, Any]], str], heading: str) -> str:
    """One cell per configuration laid out like the thesis' appendix (two axes: rows x columns;
    else a row per configuration)."""
    axes = grid_axes(data.spec)
    by_params = {tuple(c["params"][n] for n, _ in axes): c for c in data.configs}
    if len(axes) == 2:
        (rn, rows), (cn, cols) = axes
        lines = [f"| {rn} \\ {cn} | " + " | ".join(_value(c) for c in cols) + " |",
                 "|---" * (len(cols) + 1) + "|"]
        for r in rows:
            # 0 and 0.0 are one key: the spec's values find the resolved ones
            lines.append(f"| {_value(r)} | " + " | ".join(cell(by_params[(r, c)]) for c in cols) + " |")
        return "\n".join(lines)
    names = [n for n, _ in axes]
    lines = ["| " + " | ".join(names) + f" | n | {heading} |", "|---" * (len(names) + 2) + "|"]
    for c in data.configs:
        lines.append("| " + " | ".join(_value(c["params"][n]) for n in names) + f" | {c['n']} | {cell(c)} |")
    return "\n".join(lines)


def config_table(data: SweepData, field: str = "mean") -> str:
    """Mean ± standard error of each configuration."""
    se_field = "se" if field == "mean" else "events_se"
    return grid_table(data, lambda c: (field == "mean" and _diverged(c)) or _fmt(c[field], c[se_field]), "mean ± se")


def _interval(i: stats.Interval, digits: int = 1) -> str:
    return "-" if i.low is None or i.high is None else f"[{i.low:.{digits}f}, {i.high:.{digits}f}]"


def interval_table(data: SweepData, estimator: stats.Estimator) -> str:
    """Each configuration's bootstrap interval of its mean, or its IQM and the IQM's interval
    (percentile, the seeds resampled; seeded by the configuration's id as the service is)."""
    by_id = returns_by_config(data)

    def cell(c: dict[str, Any]) -> str:
        if bad := _diverged(c):
            return bad
        i = stats.bootstrap_interval(by_id.get(c["config_id"], []), estimator, LEVEL, "percentile", REPS,
                                     seed=(0, c["config_id"]))
        if estimator == "mean" or i.estimate is None:
            return _interval(i)
        return f"{i.estimate:.1f} {_interval(i)}"

    return grid_table(data, cell, f"{LEVEL:.0%} interval" if estimator == "mean" else "IQM [interval]")


def significance_summary(data: SweepData) -> str:
    names = [n for n, _ in grid_axes(data.spec)]
    params = {c["config_id"]: c["params"] for c in data.configs}
    rows = data.significance["rows"]
    same = [r for r in rows if not r["significant"]]
    text = (f"Of {len(rows)} pairwise comparisons, {len(same)} are not significantly different "
            f"(alpha {data.significance['alpha']})")
    # name whichever kind is rarer
    listed, kind = (same, "not significantly different") if 2 * len(same) <= len(rows) else (
        [r for r in rows if r["significant"]], "significantly different")
    if listed:
        text += f"; the {kind} ones: " + "; ".join(
            f"({_label(params[r['a']], names)}) vs ({_label(params[r['b']], names)})" for r in listed)
    return text + "."


def sensitivity_summary(data: SweepData) -> str:
    """Per swept parameter (Patterson et al. 2024): the best mean among the configurations having
    each of its values (the other parameters tuned), and the spread of those bests with its
    bootstrap interval (the seeds resampled, the best chosen again in every resample)."""
    by_id = returns_by_config(data)
    found = {p.name: p for p in stats.parameter_sensitivity(
        [c["params"] for c in data.configs], [np.array(by_id.get(c["config_id"], [])) for c in data.configs],
        "mean", LEVEL, REPS, seed=(0, *sorted(c["config_id"] for c in data.configs)))}  # the service's seeds
    lines = [f"| parameter | spread of the best means [{LEVEL:.0%}] | best mean per value |", "|---|---|---|"]
    for name in (n for n, _ in grid_axes(data.spec) if n in found):
        p = found[name]
        s = p.result.spread
        spread = "-" if s.estimate is None else f"{s.estimate:.1f} {_interval(s)}"
        per_value = ", ".join(f"{_value(v)}: {'-' if i.estimate is None else f'{i.estimate:.1f}'}"
                              for v, i in zip(p.values, p.result.values, strict=True))
        lines.append(f"| {name} | {spread} | {per_value} |")
    return "\n".join(lines) if len(lines) > 2 else "The sweep varies one value of each parameter."


def _checkpoints(mean: np.ndarray, steps: int) -> np.ndarray:
    """The step of each point of a curve of ``len(mean)`` evenly spaced points."""
    return (np.arange(1, len(mean) + 1) * steps) // len(mean)


def final_rate(mean: Sequence[float], steps: int) -> float:
    """A curve's reward rate over the final 10 % of steps, from the last point at or before 90 %
    (the start if there is none); a curve point is the mean return per step so far."""
    m = np.asarray(mean, dtype=float)
    points = _checkpoints(m, steps)
    k = min(int(np.searchsorted(points, 0.9 * steps, side="right")) - 1, len(m) - 2)
    start, total_start = (points[k], m[k] * points[k]) if k >= 0 else (0, 0.0)
    return float((m[-1] * points[-1] - total_start) / (points[-1] - start))


def first_goal(mean: Sequence[float], steps: int) -> int | None:
    """Mountain car: the first curve point by which the seeds have reached half a goal on
    average (goals so far = steps so far + return so far); None if none has."""
    m = np.asarray(mean, dtype=float)
    points = _checkpoints(m, steps)
    reached = points + m * points > 0.5
    return int(points[np.argmax(reached)]) if reached.any() else None


class Dip(NamedTuple):
    """A trial's worst fall and recovery of its reward rate (``deepest_dip``)."""

    depth: float  # the lesser of the best stretch before and the best after, less the stretch's own
    start: int  # the first step of that stretch (0 when there is no dip)


def deepest_dip(curve: Sequence[float] | np.ndarray, steps: int, stretches: int = 20) -> Dip:
    """How far a trial's reward rate falls and recovers at its worst: the return of each of
    ``stretches`` equal stretches of the trial (from its curve, the mean return per step so far, at
    the last point in each), and of every stretch the lesser of the best before it and the best
    after it, less its own; the largest of these, 0 for a curve that never falls and recovers. On
    mountain car a stretch's goals are its steps plus its return, so the depth is the same in goals."""
    m = np.asarray(curve, dtype=float)
    points = _checkpoints(m, steps)
    ends = np.searchsorted(points, np.arange(1, stretches + 1) * steps // stretches, side="right") - 1
    if len(m) < stretches or len(set(ends)) < stretches:
        raise ValueError(f"a curve of {len(m)} points has no {stretches} stretches")
    totals = m[ends] * points[ends]
    gained = np.diff(np.concatenate([[0.0], totals]))
    before = np.maximum.accumulate(gained)[:-2]
    after = np.maximum.accumulate(gained[::-1])[::-1][2:]
    depths = np.minimum(before, after) - gained[1:-1]
    k = int(np.argmax(depths))
    if depths[k] <= 0:
        return Dip(0.0, 0)
    return Dip(float(depths[k]), (k + 1) * steps // stretches)


def extra_measures(data: SweepData) -> str:
    """Reward rate over the final 10 % of steps; for mountain car the step of the first goal."""
    steps = data.spec["steps"]
    names = [n for n, _ in grid_axes(data.spec)]
    lines = ["| configuration | reward rate, final 10 % | first goal by step (half a goal on average) |",
             "|---|---|---|"]
    for c in data.curves:
        if not len(c["mean"]):
            continue
        first = "-"
        if data.spec["env"] == "mountaincar":
            step = first_goal(c["mean"], steps)
            first = "none" if step is None else f"≤ {step:,}"
        lines.append(f"| {_label(c['params'], names)} | {final_rate(c['mean'], steps):.4f} | {first} |")
    return "\n".join(lines)


def sensitivity_figure(data: SweepData, out: Path) -> Path:
    """Total return (or goals) with standard-error bars against the grid (thesis figs. 4.2-4.16)."""
    axes = grid_axes(data.spec)
    goals = data.spec["env"] == "mountaincar"
    field, se_field = ("events_mean", "events_se") if goals else ("mean", "se")
    fig, ax = plt.subplots(figsize=(6, 4))
    xname = axes[-1][0]
    groups: dict[Any, list[dict[str, Any]]] = {}
    for c in data.configs:
        groups.setdefault(tuple(c["params"][n] for n, _ in axes[:-1]), []).append(c)
    for key, cs in groups.items():
        cs = sorted(cs, key=lambda c: c["params"][xname])
        xs = np.arange(len(cs))
        ys = [c[field] if c[field] is not None else np.nan for c in cs]
        es = [c[se_field] or 0.0 for c in cs]
        label = _label(dict(zip([n for n, _ in axes[:-1]], key, strict=True)), [n for n, _ in axes[:-1]]) or None
        ax.errorbar(xs, ys, yerr=es, marker="o", capsize=3, label=label)
        ax.set_xticks(xs, [_value(c["params"][xname]) for c in cs])
    ax.set_xlabel(xname)
    ax.set_ylabel("goals reached" if goals else "total return")
    ax.set_title(data.key)
    if len(groups) > 1:
        ax.legend(fontsize=7)
    return _save(fig, out / f"{data.key}-sensitivity.png")


def _save(fig: Any, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def curves_figure(name: str, series: list[tuple[str, dict[str, Any]]], steps: int, out: Path) -> Path:
    """Mean reward so far with a standard-error band (thesis figs. 4.10 and 4.18)."""
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, curve in series:
        mean, se = np.array(curve["mean"]), np.array(curve["se"])
        if not len(mean):
            continue
        x = (np.arange(1, len(mean) + 1) * steps) // len(mean)
        ax.plot(x, mean, label=label)
        ax.fill_between(x, mean - se, mean + se, alpha=0.25)
    ax.set_xlabel("step")
    ax.set_ylabel("average reward so far")
    ax.set_title(name)
    ax.legend(fontsize=7)
    return _save(fig, out / f"{name}-curves.png")


def returns_by_config(data: SweepData) -> dict[int, list[float]]:
    """Each configuration's done returns in the order of their seeds (the service's order: a
    resampled interval depends on it)."""
    out: dict[int, list[float]] = {}
    for t in sorted(data.trials, key=lambda t: (t["config_id"], t["seed"])):
        if t["status"] == "done":
            out.setdefault(t["config_id"], []).append(t["total_return"])
    return out


@dataclass(frozen=True)
class Sample:
    config_id: int
    returns: list[float]


def setting_pairs(parts: list[SweepData], keys: Sequence[str]) -> list[tuple[str, int, int, Sample, Sample]]:
    """For each setting of ``keys`` that every sweep has, every pair of the sweeps (by index),
    then the best configuration of each against the best of each other (thesis figs. 4.9, 4.17).
    ``keys`` are the thesis' names: a thesis-code agent's are what they drove in its code."""
    samples = []
    for d in parts:
        by_id = returns_by_config(d)
        names = THESIS_LABELS.get(d.spec["algorithm"], {})
        samples.append({tuple(c["params"][names.get(k, k)] for k in keys):
                        Sample(c["config_id"], by_id.get(c["config_id"], [])) for c in d.configs})
    settings = [s for s in samples[0] if all(s in other for other in samples[1:])]
    pairs = [(i, j) for i in range(len(parts)) for j in range(i + 1, len(parts))]
    rows = [(", ".join(f"{k}={_value(v)}" for k, v in zip(keys, s, strict=True)), i, j, samples[i][s], samples[j][s])
            for s in settings for i, j in pairs]
    bests = [stats.best({k: v.returns for k, v in smp.items() if v.returns}) for smp in samples]
    rows += [(f"best: {bests[i]} vs {bests[j]}", i, j, samples[i][bests[i]], samples[j][bests[j]]) for i, j in pairs]
    return rows


def improvement_of(x: Sample, y: Sample) -> stats.Interval:
    """P(a run of x beats one of y) and its interval, seeded by the two configurations as the
    service seeds /improvement."""
    return stats.improvement_interval(x.returns, y.returns, LEVEL, REPS, seed=(0, x.config_id, y.config_id))


@dataclass(frozen=True)
class Reading:
    """One comparison of a table, read three ways: "A", "B" or "same" (``NO_TEST`` where a
    sample has a diverged run and a test is not defined)."""
    setting: str
    a: str  # the sweeps' keys
    b: str
    comparison: stats.Comparison
    g: float | None  # Hedges' g
    p_holm: float | None  # over the rows of the table whose test is defined (the family)
    improvement: stats.Interval  # P(A > B)
    by_test: str  # p < alpha
    by_holm: str  # the Holm-adjusted p < alpha
    by_interval: str  # the interval of P(A > B) excludes 1/2


def readings(parts: list[SweepData], keys: Sequence[str], alpha: float = 0.05) -> list[Reading]:
    """Every pair of the sweeps setting by setting, then best against best (``setting_pairs``),
    each tested, its effect size, Holm-adjusted over all of them, and its probability of improvement."""
    pairs = setting_pairs(parts, keys)
    tests = [stats.compare(x.returns, y.returns, alpha) for _, _, _, x, y in pairs]
    out = []
    for (setting, i, j, x, y), c, p_holm in zip(pairs, tests, stats.holm([c.p_value for c in tests]), strict=True):
        imp = improvement_of(x, y)
        by_test = t_test_reading(c)
        by_holm = by_test if p_holm is None or p_holm < alpha else "same"
        out.append(Reading(setting, parts[i].key, parts[j].key, c, stats.hedges_g(x.returns, y.returns), p_holm, imp,
                           by_test, by_holm, interval_reading(imp)))
    return out


def algorithm_comparison(title: str, parts: list[SweepData], keys: Sequence[str], alpha: float = 0.05) -> str:
    """Every pair of the sweeps setting by setting, then best against best; with Hedges' g,
    Holm-adjusted p-values and the probability of improvement."""
    rows = readings(parts, keys, alpha)
    lines = [f"### {title}", "",
             "| setting | A | B | mean A | mean B | test | p | Holm p | Hedges' g | significant | "
             f"P(A > B) [{LEVEL:.0%}] | by the interval |", "|---" * 12 + "|"]
    for r in rows:
        c, imp = r.comparison, r.improvement
        ma = "-" if c.mean_a is None else f"{c.mean_a:.1f}"
        mb = "-" if c.mean_b is None else f"{c.mean_b:.1f}"
        gs = "-" if r.g is None else f"{r.g:.2f}"
        p_imp = "-" if imp.estimate is None else f"{imp.estimate:.2f} {_interval(imp, 2)}"
        test = DIVERGED if c.p_value is None else f"{c.variance_test}+{c.test}"
        lines.append(f"| {r.setting} | {r.a} | {r.b} | {ma} | {mb} | {test} | {_p(c.p_value)} | {_p(r.p_holm)} |"
                     f" {gs} | {'yes' if c.significant else 'no'} | {p_imp} | {r.by_interval} |")
    tested = [r for r in rows if r.by_test != NO_TEST]
    differ = [f"{r.setting} ({r.a} vs {r.b}: t-test {r.by_test}, interval {r.by_interval})"
              for r in tested if r.by_test != r.by_interval]
    untested = (f" ({len(rows) - len(tested)} comparisons have no t-test: a sample with a diverged run)"
                if len(tested) < len(rows) else "")
    lines += ["", f"Holm's adjustment is over the {len(tested)} tests of this table{untested}. Read with intervals "
              f"(A or B better where the {LEVEL:.0%} bootstrap interval of P(A > B) excludes ½, a diverged run "
              f"below every finite one), the verdict agrees with the t-test's (p < {alpha}) at "
              f"{len(tested) - len(differ)} of {len(tested)} comparisons"
              + (f"; they differ at {'; '.join(differ)}." if differ else ".")]
    return "\n".join(lines)


def _p(x: float | None) -> str:
    return "-" if x is None else f"{x:.3g}"


NO_TEST = "no test"  # the reading of a comparison whose t-test is not defined (a diverged run)


def t_test_reading(c: stats.Comparison) -> str:
    """Which is better by the thesis' test: "A", "B", "same", or ``NO_TEST``."""
    if c.p_value is None:
        return NO_TEST
    if not c.significant or c.mean_a is None or c.mean_b is None:
        return "same"
    return "A" if c.mean_a > c.mean_b else "B"


def interval_reading(i: stats.Interval) -> str:
    """Which is better by the interval of P(A > B): "A" above ½, "B" below, else "same"."""
    if i.low is None or i.high is None:
        return "same"
    return "A" if i.low > 0.5 else "B" if i.high < 0.5 else "same"


def best_returns(data: SweepData) -> tuple[int, list[float]] | None:
    """The best configuration (by mean) of a sweep and its returns; None if nothing ran."""
    by_id = {k: v for k, v in returns_by_config(data).items() if v}
    if not by_id:
        return None
    best = stats.best(by_id)
    return best, by_id[best]


def profiles_figure(title: str, parts: list[SweepData], out: Path) -> Path | None:
    """The performance profiles of each sweep's best configuration, with their bootstrap bands."""
    bests = [(d.key, b) for d in parts if (b := best_returns(d)) is not None]
    if not bests:
        return None
    taus = stats.thresholds([np.array(r) for _, (_, r) in bests])
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, (config_id, returns) in bests:
        p = stats.performance_profile(returns, taus, LEVEL, REPS, seed=(0, config_id))
        fraction, low, high = (np.array(v, dtype=float) for v in (p.fraction, p.low, p.high))  # none is None: runs
        line = ax.step(taus, fraction, where="post", label=f"{key} (config {config_id})")[0]
        ax.fill_between(taus, low, high, step="post", alpha=0.2, color=line.get_color())
    ax.set_xlabel("total return")
    ax.set_ylabel("fraction of runs above it")
    ax.set_title(f"Performance profiles, best configurations ({LEVEL:.0%} bands)", fontsize=9)
    ax.legend(fontsize=7)
    return _save(fig, out / f"{_slug(title)}-profiles.png")


def _slug(text: str) -> str:
    """A file name of a title: its words, lower case, joined by dashes."""
    return "-".join("".join(ch if ch.isalnum() else " " for ch in text.lower()).split())[:80]


@dataclass(frozen=True)
class Comparisons:
    """Which sweeps the report compares (``specs/comparisons.yaml``)."""

    tables: list[tuple[str, list[str], list[str]]]  # (title, sweep ids, the settings compared)
    curves: list[tuple[str, list[str]]]  # (figure name, sweep ids)


def load_comparisons(path: Path) -> Comparisons:
    data = yaml.safe_load(path.read_text())
    return Comparisons([(c["title"], list(c["sweeps"]), list(c["settings"])) for c in data["comparisons"]],
                       [(c["name"], list(c["sweeps"])) for c in data["curves"]])


def compute_summary(sweeps: dict[str, SweepData]) -> str:
    """The trials' own run times, summed once per trial: what the report cost, however
    many invocations (a resumed run's wall time counts only its last one)."""
    seconds = {t["trial_id"]: t["seconds"] or 0.0 for d in sweeps.values() for t in d.trials
               if t["status"] == "done"}
    return (f"{len(seconds):,} distinct trials; their run times sum to "
            f"{sum(seconds.values()) / 3600:.2f} core-hours.")


def diverged_note(data: SweepData) -> list[str]:
    """A paragraph where runs diverged (a non-finite total return, stored as none)."""
    bad = [c for c in data.configs if c.get("diverged")]
    if not bad:
        return []
    return [f"**{sum(c['diverged'] for c in bad)} runs of {len(bad)} configurations diverged** (their total return "
            f"is not a number): those configurations read `{DIVERGED} (k of n)` where a mean or an interval would "
            "be, they are never taken for the best, they have no t-test, and the probabilities of improvement "
            "and performance profiles rank a diverged run below every finite one.", ""]


def write_report(sweeps: dict[str, SweepData], out: Path, header: str, comparisons: Comparisons) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    parts = [f"# Reproduction of the thesis' experiments\n\n{header} {compute_summary(sweeps)}\n"]
    for key, d in sweeps.items():
        fig = sensitivity_figure(d, out)
        name = d.spec["name"]
        parts += [f"## {name}" if name.startswith(f"{key}:") else f"## {key}: {name}", "",
                  f"{d.spec['env']}, {d.spec['algorithm']}, {len(d.configs)} configurations, "
                  f"{d.spec['steps']:,} steps, {len(d.trials) // max(1, len(d.configs))} seeds each.", "",
                  *diverged_note(d),
                  "Total return, mean ± standard error:", "", config_table(d), "",
                  f"Total return, {LEVEL:.0%} bootstrap interval of the mean (percentile, {REPS:,} resamples of "
                  "the seeds):", "", interval_table(d, "mean"), "",
                  f"Total return, interquartile mean and its {LEVEL:.0%} bootstrap interval:", "",
                  interval_table(d, "iqm"), ""]
        if d.spec["env"] == "mountaincar":
            parts += ["Goals reached, mean ± standard error:", "", config_table(d, "events_mean"), ""]
        parts += [significance_summary(d), "", f"![{key}]({fig.name})", "",
                  "How much the result depends on each parameter:", "", sensitivity_summary(d), "",
                  "Beyond the thesis:", "", extra_measures(d), ""]
    written: list[set[str]] = []
    for title, keys, params in comparisons.tables:
        # a comparison of fewer sweeps only stands in for a fuller one that cannot be made
        if all(k in sweeps for k in keys) and not any(set(keys) <= w for w in written):
            parts += [algorithm_comparison(title, [sweeps[k] for k in keys], params), ""]
            if profiles := profiles_figure(title, [sweeps[k] for k in keys], out):
                parts += [f"![profiles: {title}]({profiles.name})", ""]
            written.append(set(keys))
    for name, keys in comparisons.curves:
        if all(k in sweeps for k in keys):
            series = []
            for key in keys:
                d = sweeps[key]
                by_id = returns_by_config(d)
                best_id = stats.best({k: v for k, v in by_id.items() if v})
                curve = next(c for c in d.curves if c["config_id"] == best_id)
                series.append((f"{key} (best: {_label(curve['params'], [n for n, _ in grid_axes(d.spec)])})", curve))
            fig = curves_figure(name, series, sweeps[keys[0]].spec["steps"], out)
            parts += [f"### Learning curves: {name}", "", f"![{name}]({fig.name})", ""]
    path = out / "README.md"
    path.write_text("\n".join(parts))
    return path
