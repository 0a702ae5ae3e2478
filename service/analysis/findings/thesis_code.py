"""The thesis' sweeps as the thesis' own code computes them (``thesis-code/``), read against the
thesis' claims: where the code's agents give what the thesis reports, its numbers measured the
code (with its departures from the text), not the algorithms the text describes.

Settings are named as the thesis names them. Its double actor-critic's step-size labels drove
the other level in the code (``THESIS_LABELS``): the sweeps store what the code took, and these
rows translate back."""

from collections.abc import Callable
from typing import Any

from core import stats
from core.thesis_code import THESIS_LABELS
from service.analysis.findings import cartpole, mountaincar
from service.analysis.findings.intervals import FIG_4_9, FIG_4_17, figure
from service.analysis.findings.measures import (
    GREEK,
    DipSample,
    Measured,
    g,
    num,
    p,
    params_of,
    same,
    setting,
    significant,
    span,
    table,
    value,
)
from service.analysis.findings.source import Block, Compared, Load, compared, count, read_as
from service.analysis.report import SweepData, first_goal

FOLDER = "thesis-code"
LABELS = THESIS_LABELS["thesis_double_ac"]


def _code(**thesis: Any) -> dict[str, Any]:
    """A slice of a double actor-critic sweep named by the thesis' labels, as the code's parameters."""
    return {LABELS.get(k, k): v for k, v in thesis.items()}


def _trace(m: Measured) -> list[str]:
    ns = same(m.pairs())
    by = {lam: span(m.means(lambda_theta=lam), 1) for lam in (0.75, 0, 0.9375)}
    return [cartpole.TRACE,
            f"{len(ns)} of {len(m.pairs())} pairs not significant, {m.sharing(ns, 'lambda_theta')} of them with the "
            f"same λ_θ; λ_θ decides whatever λ_w: 0.75 gives {by[0.75]}, 0 gives {by[0]}, 0.9375 gives {by[0.9375]}",
            "agrees on the counts; the thesis' reading (λ_w matters, λ_θ does not) is the reverse of them — in the "
            "code λ_θ also decays both type-level traces (`type_decay_theta`)"]


def _type_steps(m: Measured) -> list[str]:
    high, rest = _code(alpha_w_hat=0.1), _code(alpha_w_hat=(0.0001, 0.001, 0.01))
    against = m.pairs(high, rest)
    within = m.pairs(rest)
    return [cartpole.TYPE_STEPS,
            f"{len(significant(m.pairs()))} of {len(m.pairs())} significant: {len(significant(against))} of the "
            f"{len(against)} pairs of α̂_w = 0.1 against the rest, {len(significant(within))} of the {len(within)} "
            f"among α̂_w ≤ 0.01; α̂_w = 0.1 gives {span(m.means(**high), 1)}, α̂_w ≤ 0.01 "
            f"{span(m.means(**rest), 1)} whatever α̂_θ",
            "agrees"]


def _avg_reward(m: Measured) -> list[str]:
    return [cartpole.AVG_REWARD,
            f"{len(significant(m.pairs()))} of {len(m.pairs())} significant; {span(m.means(), 1)}, the best at "
            f"{m.setting(m.best())} ({m.shown(m.best(), 1)})",
            "agrees"]


def _epsilon(m: Measured) -> list[str]:
    return [cartpole.EPSILON, cartpole.epsilon_reading(m, 1), "agrees"]


def _low_steps(truncated: Measured, clipped: Measured) -> list[str]:
    def read(m: Measured) -> str:
        big, small = _code(alpha_theta=(0.01, 0.1)), _code(alpha_theta=(0.0001, 0.001))
        return (f"α_θ ≥ 0.01 gives {span(m.means(**big), 1)} whatever α_w, α_θ ≤ 0.001 gives "
                f"{span(m.means(**small), 1)} by α_w")
    return [cartpole.LOW_STEPS, f"truncated: {read(truncated)}; clipped: {read(clipped)}", "agrees"]


def _truncated_vs_clipped(c: Compared) -> list[str]:
    return [cartpole.TRUNCATED_VS_CLIPPED,
            f"{len(c.settings) - count(c.settings, 'by_test', 'same')} of {len(c.settings)} settings significant at "
            f"p < 0.05; best vs best p = {p(c.best.comparison.p_value)}",
            "agrees"]


def _multilevel_vs_single(truncated: Compared, clipped: Compared, trunc: Measured, clip: Measured,
                          single: Measured) -> list[str]:
    def read(c: Compared, multi: Measured) -> str:
        return (f"multilevel better at {count(c.settings, 'by_test', 'A')} of {len(c.settings)} settings "
                f"({'; '.join(read_as(c, 'A'))}), single-level at {count(c.settings, 'by_test', 'B')}; best vs best "
                f"{multi.shown(multi.best(), 1)} against {single.shown(single.best(), 1)} "
                f"(p = {p(c.best.comparison.p_value)}, g = {g(c.best.g)})")
    return [cartpole.MULTILEVEL, f"truncated: {read(truncated, trunc)}. Clipped: {read(clipped, clip)}",
            "agrees best against best (the code's double actor-critic at the thesis' settings); disagrees setting "
            "by setting: where its Gaussian actors' step α_θ ≥ 0.01 it learns nothing"]


def cartpole_table(load: Load) -> str:
    d = load(FOLDER, cartpole.SWEEPS)
    m = {k: Measured(v) for k, v in d.items()}
    truncated_vs_clipped, truncated, clipped = figure(load, (FOLDER, FIG_4_9[1]))
    rows = [_trace(m["cp-trace"]), _type_steps(m["cp-high-step"]), _avg_reward(m["cp-avg-reward"]),
            _epsilon(m["cp-epsilon"]), _low_steps(m["cp-low-step-truncated"], m["cp-low-step-clipped"]),
            _truncated_vs_clipped(truncated_vs_clipped),
            _multilevel_vs_single(truncated, clipped, m["cp-low-step-truncated"], m["cp-low-step-clipped"],
                                  m["cp-single"])]
    return table(["thesis (§4.2)", "the thesis' code (`thesis-code/`; the thesis' labels)",
                  "the code gives the thesis' finding"], rows)


def _clusters(m: Measured, name: str) -> str:
    """The groups of configurations joined by pairs whose test does not separate them (along the
    one parameter ``name``), with their goals, and those that differ from every other."""
    ns = same(m.pairs())
    groups = m.groups(ns)
    every_pair_alike = all(all(r in ns for r in m.pairs({name: tuple(c["params"][name] for c in group)}))
                           for group in groups)
    grouped = {c["config_id"] for group in groups for c in group}
    shown = [f"{{{', '.join(value(c['params'][name]) for c in group)}}} "
             f"({span([c['mean'] + m.offset for c in group], 1)})" for group in groups]
    alone = [f"{value(c['params'][name])} ({num(c['mean'] + m.offset, 1)})"
             for c in m.configs() if c["config_id"] not in grouped]
    kind = "in which no pair differs" if every_pair_alike else "joined by pairs that do not differ"
    return f"{len(groups)} groups {kind}: {' and '.join(shown)}; {', '.join(alone)} differ from every other"


def _mc_epsilon(m: Measured) -> list[str]:
    return [mountaincar.EPSILON,
            f"{len(same(m.pairs()))} of {len(m.pairs())} not significant; by ε (goals), {_clusters(m, 'epsilon')}",
            "agrees, to the count and the clusters"]


def _mc_avg_reward(m: Measured) -> list[str]:
    zero = m.at_zero()
    pairs = same(m.pairs())
    between_zero = m.pairs({"alpha_r": tuple(c["params"]["alpha_r"] for c in zero)})
    best = m.best()
    return [mountaincar.AVG_REWARD,
            f"{len(pairs)} of {len(m.pairs())} not significant, {len(same(between_zero))} of them between the "
            f"zero-return values ({', '.join('α_r ' + value(c['params']['alpha_r']) for c in zero)}: no goal in any of "
            f"the {zero[0]['n']} seeds); goals by α_r from 1e-4 to 1: "
            f"{', '.join(num(c['mean'] + m.offset) for c in m.configs())} — the best at {m.setting(best)} "
            f"({m.shown(best, 1)}), the extreme 1e-4 below it",
            f"agrees ({len(pairs)} of {len(m.pairs())} against the thesis' 4, one between two zero returns)"]


def _zero_settings(m: Measured, row: str, column: str) -> str:
    """The configurations at no goal, by the value of ``row`` ("α_w 1e-4: α_θ 1e-4, 0.001")."""
    zero = m.at_zero()
    return "; ".join(f"{GREEK[row]} {value(r)}: {GREEK[column]} "
                     + ", ".join(value(c["params"][column]) for c in zero if c["params"][row] == r)
                     for r in sorted({c["params"][row] for c in zero}))


def _mc_clipped(m: Measured) -> list[str]:
    zero = {c["config_id"] for c in m.at_zero()}
    ns = same(m.pairs())
    among = [r for r in ns if r["a"] in zero and r["b"] in zero]
    joined = [r for r in ns if (r["a"] in zero) != (r["b"] in zero)]
    rest = [r for r in ns if r["a"] not in zero and r["b"] not in zero]
    by_id = {c["config_id"]: c for c in m.configs()}
    partners = sorted({r["a"] if r["b"] in zero else r["b"] for r in joined})
    groups = " and ".join("{" + "; ".join(m.setting(c) for c in group) + "} ("
                          + span([c["mean"] + m.offset for c in group], 1) + ")" for group in m.groups(rest))
    return [mountaincar.CLIPPED,
            f"{len(zero)} of {len(m.configs())} settings at no goal in any of the {m.configs()[0]['n']} seeds "
            f"({_zero_settings(m, 'alpha_w', 'alpha_theta')}); {len(ns)} of {len(m.pairs())} pairs not significant: "
            f"{len(among)} between those, {len(joined)} between one of them and "
            f"{', '.join(f'{m.setting(by_id[i])} ({m.shown(by_id[i], 1)})' for i in partners)}, {len(rest)} among "
            f"the others, which they join into {groups}",
            _against([("settings at zero", len(zero), 8), ("pairs not significant between them", len(among), 28),
                      ("pairs between them and others", len(joined), 8), ("those others", len(partners), 1),
                      ("pairs among the rest", len(rest), 10)])]


def _against(counts: list[tuple[str, Any, Any]]) -> str:
    """A verdict on what the thesis' text states: (what, the code's, the thesis') for each."""
    agree = [what for what, code, thesis in counts if code == thesis]
    differ = [f"{what} ({value(code)} here, {value(thesis)} in the thesis)" for what, code, thesis in counts
              if code != thesis]
    if not differ:
        return f"agrees, on every count stated ({', '.join(agree)})"
    return (f"agrees on {', '.join(agree)}; " if agree else "") + f"differs on {'; '.join(differ)}"


def _mc_trace(m: Measured) -> list[str]:
    zero = {c["config_id"] for c in m.at_zero()}
    ns = same(m.pairs())
    among = [r for r in ns if r["a"] in zero and r["b"] in zero]
    rest = [r for r in ns if r not in among]
    alike = m.sharing(rest, "lambda_w")
    by = {lam: span(m.means(lambda_w=lam), 1) for lam in (0, 0.75, 0.9375)}
    return [mountaincar.TRACE,
            f"{len(ns)} of {len(m.pairs())} not significant, {len(among)} of them between two of the {len(zero)} "
            f"configurations at no goal, {alike} of the other {len(rest)} with the same λ_w; "
            f"by λ_w, whatever λ_θ: 0 reaches {by[0]} goals, 0.75 {by[0.75]}, 0.9375 {by[0.9375]}",
            _against([("configurations at zero", len(zero), 2), ("pairs not significant", len(ns), 5),
                      ("pairs not significant between two at zero", len(among), 1),
                      ("other pairs not significant", len(rest), 4),
                      ("other pairs not significant with the same λ_w", alike, 4)])]


def _mc_truncated(m: Measured) -> list[str]:
    zero = m.at_zero()
    by = "; ".join(f"α_w {value(w)}: {span(m.means(alpha_w=w), 1)}" for w in (0.0001, 0.001, 0.01, 0.1))
    return [mountaincar.TRUNCATED,
            f"{len(zero)} of {len(m.configs())} settings at no goal in any seed; goals by α_w, whatever α_θ: {by}",
            _against([("settings at zero", len(zero), 12),
                      ("every one at zero but those of α_w 0.1",
                       zero == [c for c in m.configs() if c["params"]["alpha_w"] != 0.1], True)])]


# fig. 4.17 in the thesis' text: the settings where two of the agents do not differ significantly, the
# comparisons of identical samples (both at zero return: no test) aside; best against best every pair differs
FIG_4_17_SAME = {"mc-low-step-clipped": {"α_w 0.01, α_θ 0.1", "α_w 0.1, α_θ 0.1"},
                 "mc-low-step-truncated": {"α_w 0.1, α_θ 0.1"}, "mc-low-step-clipped/mc-low-step-truncated":
                 {"α_w 1e-4, α_θ 0.1"}}


def _mc_multilevel(clip: Measured, trunc: Measured, single: Measured) -> list[str]:
    agents = {m.data.key: m for m in (clip, trunc, single)}
    parts, alike, best_differ = [], {}, []
    for c in (compared(title, agents[a].data, agents[b].data) for title, a, b in FIG_4_17[1]):
        a, b = agents[c.a], agents[c.b]
        identical = [r for r in c.settings if a.mean(**params_of(r.setting)) == b.mean(**params_of(r.setting)) == 0]
        same_here = [setting(r.setting) for r in c.settings if r.by_test == "same" and r not in identical]
        alike[c.a if c.b == single.data.key else f"{c.a}/{c.b}"] = set(same_here)
        best_differ.append(c.best.by_test != "same")
        first, second = c.title.split(" (")[0].split(" vs ")
        parts.append(f"{first.lower()} vs {second}: {first.lower()} better at {count(c.settings, 'by_test', 'A')} of "
                     f"{len(c.settings)} settings, {second} at {count(c.settings, 'by_test', 'B')}, not significantly "
                     f"different at {len(same_here)} ({'; '.join(same_here) or 'none'})"
                     + (f", {len(identical)} more both at no goal in every seed" if identical else "")
                     + f"; best against best p = {p(c.best.comparison.p_value)}")
    return [mountaincar.MULTILEVEL,
            ". ".join(parts) + f". The best: single-level {single.shown(single.best())} goals, clipped "
            f"{clip.shown(clip.best())}, truncated {trunc.shown(trunc.best())}",
            _against([*((f"the settings where {pair.replace('mc-low-step-', '').replace('/', ' and ')} "
                         + ("" if "/" in pair else "and single-level ") + "do not differ",
                         "; ".join(sorted(alike[pair])) or "none", "; ".join(sorted(settings)))
                        for pair, settings in FIG_4_17_SAME.items()),
                      ("every best against best significant", all(best_differ), True)])]


def _mc_curves(clip: Measured, single: Measured) -> list[str]:
    """Fig. 4.18 (the best configurations' learning curves): when each first reaches the goal, and
    how far each seed's goal rate falls and recovers at its worst (``report.deepest_dip``)."""
    steps = clip.data.spec["steps"]
    best = {"clipped CATV": (clip, clip.best()), "single-level": (single, single.best())}
    dips = {name: DipSample.of(m, c) for name, (m, c) in best.items()}
    first = {name: first_goal(m.curve(c), steps) for name, (m, c) in best.items()}
    catv, lone = dips["clipped CATV"], dips["single-level"]
    test = stats.compare(catv.depths, lone.depths)
    starts = catv.falling()

    def shown(name: str) -> str:
        m, c = best[name]
        at = "never" if first[name] is None else f"by step {first[name]:,}"
        return (f"{name}'s best ({m.setting(c)}) reaches half a goal on average {at}; its seeds' deepest fall and "
                f"recovery of the goals per {steps // 20:,} steps: {span(dips[name].depths)}")
    dip = test.significant and catv.depth() > lone.depth() and \
        len(starts) == len(catv.depths) and all(300_000 <= s < 500_000 for s in starts)
    return [mountaincar.CURVES,
            f"{shown('clipped CATV')}, starting at {span(starts or [0])} steps in the {len(starts)} seeds that fall; "
            f"{shown('single-level')} (the depths' {test.test} test, p = {p(test.p_value)})",
            "agrees on the dip: every seed of CATV's falls and recovers between 300,000 and 500,000 steps, deeper "
            "than single-level's" if dip else "disagrees on the dip: not in every seed near 400,000 steps"]


def _finished(data: SweepData) -> bool:
    """Whether every configuration of a sweep has all its seeds (a sweep of the long run may not yet)."""
    return all(c["n"] == data.spec["seeds"] for c in data.configs)


# the table's rows, each with the sweeps it reads, in the thesis' order; a row is shown once they are finished
MOUNTAINCAR_ROWS: list[tuple[list[str], Callable[..., list[str]]]] = [
    (["mc-trace"], _mc_trace), (["mc-epsilon"], _mc_epsilon), (["mc-avg-reward"], _mc_avg_reward),
    (["mc-low-step-clipped"], _mc_clipped), (["mc-low-step-truncated"], _mc_truncated),
    (["mc-low-step-clipped", "mc-low-step-truncated", "mc-single"], _mc_multilevel),
    (["mc-low-step-clipped", "mc-single"], _mc_curves)]
MOUNTAINCAR_SWEEPS = ["mc-trace", "mc-epsilon", "mc-avg-reward", "mc-low-step-clipped", "mc-low-step-truncated",
                      "mc-single"]


def mountaincar_table(load: Load) -> str:
    d = load(FOLDER, MOUNTAINCAR_SWEEPS)
    rows = [row(*(Measured.goals(d[k]) for k in keys)) for keys, row in MOUNTAINCAR_ROWS
            if all(_finished(d[k]) for k in keys)]
    running = [f"{k} ({sum(c['n'] for c in d[k].configs):,} of {len(d[k].configs) * d[k].spec['seeds']:,} trials)"
               for k in MOUNTAINCAR_SWEEPS if not _finished(d[k])]
    shown = table(["thesis (§4.3)", "the thesis' code (`thesis-code/`), in goals",
                   "the code gives the thesis' finding"], rows)
    return shown + (f"\n\nNot yet finished: {', '.join(running)}." if running else "")


BLOCKS: dict[str, Block] = {"thesis-code-cartpole-table": cartpole_table,
                            "thesis-code-mountaincar-table": mountaincar_table}
