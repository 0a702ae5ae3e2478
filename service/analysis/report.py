"""The reproduction report: the thesis' tables, significance summaries, figures and
algorithm comparisons, written from the sweeps' answers (a running service's, or the
store's in this process).

Beyond the thesis' own analysis each comparison carries Hedges' g and a
Holm-adjusted p-value, and each configuration the reward rate over the final 10 %
of steps and (mountain car) the step by which the first goal was reached.
"""

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from core import stats  # noqa: E402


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


def fetch(client: Source, key: str, sweep_id: int, alpha: float = 0.05) -> SweepData:
    sweep = client.sweep(sweep_id)
    return SweepData(key, sweep_id, sweep["spec"], client.results(sweep_id), client.significance(sweep_id, alpha),
                     client.curves(sweep_id), client.trials(sweep_id))


def grid_axes(spec: dict[str, Any]) -> list[tuple[str, list[Any]]]:
    return [(name, list(values)) for name, values in spec.get("grid", {}).items()]


def _fmt(mean: float | None, se: float | None) -> str:
    if mean is None:
        return "-"
    return f"{mean:.1f} ± {se:.1f}" if se is not None else f"{mean:.1f}"


def _value(v: Any) -> str:
    return f"{v:g}" if isinstance(v, float | int) and not isinstance(v, bool) else str(v)


def _label(params: dict[str, Any], names: Sequence[str]) -> str:
    return ", ".join(f"{n}={_value(params[n])}" for n in names)


def config_table(data: SweepData, field: str = "mean") -> str:
    """Mean ± standard error laid out like the thesis' appendix (two axes: rows x columns)."""
    axes = grid_axes(data.spec)
    se_field = "se" if field == "mean" else "events_se"
    by_params = {tuple(c["params"][n] for n, _ in axes): c for c in data.configs}
    if len(axes) == 2:
        (rn, rows), (cn, cols) = axes
        lines = [f"| {rn} \\ {cn} | " + " | ".join(_value(c) for c in cols) + " |",
                 "|---" * (len(cols) + 1) + "|"]
        for r in rows:
            # 0 and 0.0 are one key: the spec's values find the resolved ones
            cells = [_fmt(by_params[(r, c)][field], by_params[(r, c)][se_field]) for c in cols]
            lines.append(f"| {_value(r)} | " + " | ".join(cells) + " |")
        return "\n".join(lines)
    names = [n for n, _ in axes]
    lines = ["| " + " | ".join(names) + " | n | mean ± se |", "|---" * (len(names) + 2) + "|"]
    for c in data.configs:
        lines.append("| " + " | ".join(_value(c["params"][n]) for n in names) + f" | {c['n']} | "
                     + _fmt(c[field], c[se_field]) + " |")
    return "\n".join(lines)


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


def extra_measures(data: SweepData) -> str:
    """Reward rate over the final 10 % of steps (from the last curve point at or before 90 %);
    for mountain car the step of the first goal."""
    steps = data.spec["steps"]
    names = [n for n, _ in grid_axes(data.spec)]
    lines = ["| configuration | reward rate, final 10 % | first goal by step (median over seeds) |",
             "|---|---|---|"]
    for c in data.curves:
        mean = np.array(c["mean"])
        if not len(mean):
            continue
        points = (np.arange(1, len(mean) + 1) * steps) // len(mean)
        # from the last checkpoint at or before 90 % of the steps (the start if there is none)
        k = int(np.searchsorted(points, 0.9 * steps, side="right")) - 1
        k = min(k, len(mean) - 2)
        start, total_start = (points[k], mean[k] * points[k]) if k >= 0 else (0, 0.0)
        rate = (mean[-1] * points[-1] - total_start) / (points[-1] - start)
        first = "-"
        if data.spec["env"] == "mountaincar":
            # goals so far = steps so far + return so far; the first checkpoint with one
            reached = points + mean * points > 0.5
            first = f"≤ {int(points[np.argmax(reached)]):,}" if reached.any() else "none"
        lines.append(f"| {_label(c['params'], names)} | {rate:.4f} | {first} |")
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
    out: dict[int, list[float]] = {}
    for t in data.trials:
        if t["status"] == "done":
            out.setdefault(t["config_id"], []).append(t["total_return"])
    return out


def algorithm_comparison(title: str, parts: list[SweepData], keys: Sequence[str], alpha: float = 0.05) -> str:
    """For each setting of ``keys``, every pair of the sweeps compared (thesis figs. 4.9, 4.17),
    then best against best; with Hedges' g and Holm-adjusted p-values."""
    samples = []
    for d in parts:
        by_id = returns_by_config(d)
        samples.append({tuple(c["params"][k] for k in keys): by_id.get(c["config_id"], []) for c in d.configs})
    settings = [s for s in samples[0] if all(s in other for other in samples[1:])]
    rows = []
    for s in settings:
        for i in range(len(parts)):
            for j in range(i + 1, len(parts)):
                c = stats.compare(samples[i][s], samples[j][s], alpha)
                rows.append((", ".join(f"{k}={_value(v)}" for k, v in zip(keys, s, strict=True)), parts[i].key,
                             parts[j].key, c, stats.hedges_g(samples[i][s], samples[j][s])))
    bests = [stats.best({k: v for k, v in smp.items() if v}) for smp in samples]
    for i in range(len(parts)):
        for j in range(i + 1, len(parts)):
            a, b = samples[i][bests[i]], samples[j][bests[j]]
            rows.append((f"best: {bests[i]} vs {bests[j]}", parts[i].key, parts[j].key, stats.compare(a, b, alpha),
                         stats.hedges_g(a, b)))
    adjusted = stats.holm([r[3].p_value for r in rows])
    lines = [f"### {title}", "", "| setting | A | B | mean A | mean B | test | p | Holm p | Hedges' g | significant |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for (setting, name_a, name_b, c, g), p_adj in zip(rows, adjusted, strict=True):
        ma = "-" if c.mean_a is None else f"{c.mean_a:.1f}"
        mb = "-" if c.mean_b is None else f"{c.mean_b:.1f}"
        gs = "-" if g is None else f"{g:.2f}"
        lines.append(f"| {setting} | {name_a} | {name_b} | {ma} | {mb} | {c.variance_test}+{c.test} | {c.p_value:.3g} |"
                     f" {p_adj:.3g} | {gs} | {'yes' if c.significant else 'no'} |")
    return "\n".join(lines)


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


def write_report(sweeps: dict[str, SweepData], out: Path, header: str, comparisons: Comparisons) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    parts = [f"# Reproduction of the thesis' experiments\n\n{header} {compute_summary(sweeps)}\n"]
    for key, d in sweeps.items():
        fig = sensitivity_figure(d, out)
        name = d.spec["name"]
        parts += [f"## {name}" if name.startswith(f"{key}:") else f"## {key}: {name}", "",
                  f"{d.spec['env']}, {d.spec['algorithm']}, {len(d.configs)} configurations, "
                  f"{d.spec['steps']:,} steps, {len(d.trials) // max(1, len(d.configs))} seeds each.", "",
                  "Total return, mean ± standard error:", "", config_table(d), ""]
        if d.spec["env"] == "mountaincar":
            parts += ["Goals reached, mean ± standard error:", "", config_table(d, "events_mean"), ""]
        parts += [significance_summary(d), "", f"![{key}]({fig.name})", "", "Beyond the thesis:", "",
                  extra_measures(d), ""]
    written: list[set[str]] = []
    for title, keys, params in comparisons.tables:
        # a comparison of fewer sweeps only stands in for a fuller one that cannot be made
        if all(k in sweeps for k in keys) and not any(set(keys) <= w for w in written):
            parts += [algorithm_comparison(title, [sweeps[k] for k in keys], params), ""]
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
