"""The thesis' mountain car findings (§4.3) beside this run's, and the two of its code's bugs run
as explanations: every figure read from ``mountaincar/``, ``mountaincar-thesis-greedy/`` and
``mountaincar-fixed-start/``, in goals reached (steps + total return); the thesis' claims and
the verdicts are the text's judgement, written here once."""

from typing import Any

from service.analysis.findings.intervals import FIG_4_17, figure
from service.analysis.findings.measures import Measured, g, num, p, params_of, same, setting, span, table
from service.analysis.findings.source import (
    LOW_EPSILON,
    STEP_SIZES,
    Block,
    Compared,
    Load,
    agreeing,
    compared,
    count,
    read_as,
)
from service.analysis.report import Reading, final_rate, first_goal, readings

SWEEPS = ["mc-trace", "mc-epsilon", "mc-avg-reward", "mc-low-step-clipped", "mc-low-step-truncated",
          "mc-single", "mc-double-ac"]

# the thesis' claims, as its text states them (``thesis_code`` reads them too)
TRACE = ("Trace decays (fig. 4.11): 5 of 36 pairs not significant, one between two zero-return configurations, "
         "the other four with the same λ_w; the critic's decay matters more than the actor's")
EPSILON = ("ε of CATV (fig. 4.12): 6 of 28 not significant, two clusters {0, 0.0001, 0.0005} and "
           "{0.005, 0.01, 0.05}; ε matters between low and high values")
AVG_REWARD = ("Average-reward step (fig. 4.13): 4 of 36 not significant, one of them between the two zero-return "
              "values; smaller steps better, except at the extreme")
CLIPPED = "Low-level step sizes, clipped (fig. 4.14): 8 of 16 settings at zero return; step sizes matter"
TRUNCATED = ("Truncated actors (fig. 4.15): zero return except at α_w = 0.1; \"truncated distributions do not work "
             "for mountain car\"")
MULTILEVEL = ("Multilevel vs single-level (fig. 4.17): single-level significantly better at almost every setting and "
              "best against best; \"multilevel actions cannot match regular actor-critic\"")
CURVES = ("Learning curves (fig. 4.18): multilevel starts learning much later; a dip near 400,000 steps in "
          "every trial")


def _at_zero(m: Measured) -> str:
    """How many configurations never reach the goal (the thesis' "zero return")."""
    zero = m.at_zero()
    return "no configuration at zero" if not zero else f"{len(zero)} configurations at zero"


def _of(rows: list[dict[str, Any]]) -> str:
    return f"{len(same(rows))} of {len(rows)} not significant"


def _trace(m: Measured) -> list[str]:
    ns = same(m.pairs())
    return [TRACE,
            f"{_of(m.pairs())}, {m.sharing(ns, 'lambda_w')} of them between configurations with the same λ_w; "
            f"{_at_zero(m)}. λ_w decides: λ_w = 0 reaches {span(m.means(lambda_w=0))} goals, 0.75 reaches "
            f"{span(m.means(lambda_w=0.75))}, 0.9375 only {span(m.means(lambda_w=0.9375))}, whatever λ_θ",
            "agrees; but the λ_w = 0.9375 that the thesis then uses for every other mountain car sweep is by far "
            "CATV's worst here", ""]


def _epsilon(m: Measured) -> list[str]:
    low = m.pairs({"epsilon": LOW_EPSILON})
    return [EPSILON,
            f"{_of(m.pairs())}; ε ≤ 0.01: {span(m.means(epsilon=LOW_EPSILON))} goals ({len(same(low))} of their "
            f"{len(low)} pairs not significant; "
            f"ε = 0 included: {m.shown(m.one(epsilon=0))}), ε = 0.05 ({num(m.mean(epsilon=0.05))}) and ε = 0.1 "
            f"({m.shown(m.one(epsilon=0.1))}) far worse — and 0.1 is the ε of every other CATV sweep",
            "agrees that low and high ε differ; the clusters differ", ""]


def _avg_reward(m: Measured) -> list[str]:
    best, worst = m.best(), m.worst()
    return [AVG_REWARD,
            f"{_of(m.pairs())}; {_at_zero(m)}; no trend with the step: {m.setting(best)} best ({m.shown(best)} "
            f"goals), {m.setting(worst)} worst ({m.shown(worst)}); α_r = 0.0005, the value of every other mountain "
            f"car sweep: {m.shown(m.one(alpha_r=0.0005))}. All nine ({span(m.means())}) sit near the floor of "
            "λ_w = 0.9375 (above)",
            "agrees that α_r matters; disagrees on \"smaller is better\" and on the zero returns", ""]


def _clipped(m: Measured) -> list[str]:
    best = m.best()
    return [CLIPPED,
            f"{_at_zero(m)} ({span(m.means())} goals); {len(same(m.pairs()))} of {len(m.pairs())} pairs not "
            f"significant; the critic's step decides: α_w ≤ 0.001 reaches {span(m.means(alpha_w=(0.0001, 0.001)))} "
            f"goals, α_w ≥ 0.01 only {span(m.means(alpha_w=(0.01, 0.1)))}, whatever α_θ (best {m.setting(best)}: "
            f"{m.shown(best)})",
            "agrees that step sizes matter; disagrees on the zero returns", ""]


def _truncated(m: Measured, clip: Measured, clipped_vs_truncated: Compared) -> list[str]:
    c = clipped_vs_truncated
    return [TRUNCATED,
            f"{_at_zero(m)} ({span(m.means())} goals); like clipped, the critic's step decides (α_w ≤ 0.001: "
            f"{span(m.means(alpha_w=(0.0001, 0.001)))}; α_w = 0.01: {span(m.means(alpha_w=0.01))}; α_w = 0.1 — "
            f"the thesis' only working one — {span(m.means(alpha_w=0.1))}). Truncated vs clipped: significantly "
            f"different at {len(c.settings) - count(c.settings, 'by_test', 'same')} of the {len(c.settings)} "
            f"settings; best against best {m.shown(m.best())} vs {clip.shown(clip.best())}, "
            f"p = {p(c.best.comparison.p_value)}",
            "disagrees: truncated works as well as clipped", ""]


def _in_table(rows: list[Reading], a: str, b: str) -> list[Reading]:
    """The settings (not best against best) of one pair of sweeps in a report's many-sweep table."""
    return [r for r in rows if (r.a, r.b) == (a, b) and not r.setting.startswith("best")]


def _multilevel_vs_single(clipped: Compared, truncated: Compared, clipped_vs_truncated: Compared,
                          three: list[Reading], clip: Measured, trunc: Measured, single: Measured) -> list[str]:
    single_better = [r for r in clipped.settings if r.by_test == "B"]
    in_three = _in_table(three, clip.data.key, single.data.key)
    gs = [r.g for r in single_better if r.g is not None]
    wins = [r.setting for r in clipped.settings if r.by_test == "A"]
    single_there = [single.mean(**params_of(s)) for s in wins]
    clip_there = [clip.mean(**params_of(s)) for s in wins]
    cb, tb = clipped.best, truncated.best
    sb = single.best()
    differ = len(clipped_vs_truncated.settings) - count(clipped_vs_truncated.settings, "by_test", "same")
    return [MULTILEVEL,
            f"single-level significantly better at {len(single_better)} of the {len(clipped.settings)} settings "
            f"({count(clipped.settings, 'by_holm', 'B')} also after Holm's adjustment over the {len(clipped.rows)} "
            f"tests of clipped against single-level; {count(in_three, 'by_holm', 'B')} over the {len(three)} of "
            f"the mountain car report's three-sweep table; Hedges' g {span(gs, 1)}), not significantly different at "
            f"{count(clipped.settings, 'by_test', 'same')}, and CATV better at {len(wins)} — "
            f"{'; '.join(map(setting, wins))} — where single-level reaches {span(single_there)} goals against "
            f"{span(clip_there)}. Best against best: single-level ({single.setting(sb)}) {single.shown(sb)} goals, "
            f"CATV ({clip.setting(clip.best())}) {clip.shown(clip.best())} ({cb.comparison.test.capitalize()}, "
            f"p = {p(cb.comparison.p_value)}, g = {num(cb.g or 0, 1)}). Truncated CATV the same way: single-level "
            f"better at {count(truncated.settings, 'by_test', 'B')} settings, truncated at "
            f"{count(truncated.settings, 'by_test', 'A')} ({'; '.join(read_as(truncated, 'A'))}), "
            f"{count(truncated.settings, 'by_test', 'same')} not significant; best against best "
            f"{trunc.shown(trunc.best())} (p = {p(tb.comparison.p_value)}, g = {num(tb.g or 0, 1)}); clipped vs "
            f"truncated significantly different at {differ} settings"
            ", where the thesis found them different at almost every setting",
            "**agrees** on multilevel vs single-level; disagrees on clipped vs truncated",
            f"agrees: the interval's verdict is the t-test's at {agreeing(clipped)} of {len(clipped.rows)} "
            f"comparisons (clipped) and {agreeing(truncated)} of {len(truncated.rows)} (truncated); clipped vs "
            f"truncated: best against best the interval reads {_word(clipped_vs_truncated.best.by_interval)}, the "
            f"t-test {_word(clipped_vs_truncated.best.by_test)}"]


def _word(verdict: str) -> str:
    return {"A": "clipped better", "B": "truncated better", "same": "no difference"}[verdict]


def _curves(clip: Measured, single: Measured) -> list[str]:
    steps = clip.data.spec["steps"]
    learning = clip.configs(alpha_w=(0.0001, 0.001))
    firsts = [f for c in learning if (f := first_goal(clip.curve(c), steps)) is not None]
    cb, sb = clip.best(), single.best()
    return [CURVES,
            f"CATV's first goal is not later (half a goal on average by step {span(firsts)} for the clipped "
            f"configurations with α_w ≤ 0.001, by {first_goal(single.curve(sb), steps):,} for single-level's "
            f"best), but it improves far more slowly (reward rate over the last 10 % of steps "
            f"{num(final_rate(clip.curve(cb), steps), 4)} vs {num(final_rate(single.curve(sb), steps), 4)} for "
            "the best configurations); no dip in the mean curve of the best CATV configuration, with random starts "
            "or with the thesis' fixed start (below)",
            "disagrees on \"later\" (it is slower, not later); the dip does not appear", ""]


def _double_ac(three: list[Reading], dac: Measured, clip: Measured, single: Measured) -> list[str]:
    vs_catv = _in_table(three, dac.data.key, clip.data.key)
    vs_single = _in_table(three, dac.data.key, single.data.key)
    best_catv = next(r for r in three if r.setting.startswith("best") and (r.a, r.b) == (dac.data.key, clip.data.key))
    best_single = next(r for r in three
                       if r.setting.startswith("best") and (r.a, r.b) == (dac.data.key, single.data.key))
    b = dac.best()
    return ["(not run by the thesis, §4.3.1) Double Actor-Critic on mountain car",
            f"best {dac.shown(b)} goals ({dac.setting(b)}); better than CATV at {count(vs_catv, 'by_test', 'A')} of "
            f"{len(vs_catv)} settings, worse at {count(vs_catv, 'by_test', 'B')} (best vs best "
            f"p = {p(best_catv.comparison.p_value)}, g = {g(best_catv.g)}; Holm {p(best_catv.p_holm)} over the "
            f"{len(three)} tests of the report's three-sweep table); against single-level, better at "
            f"{count(vs_single, 'by_test', 'A')} settings "
            f"({'; '.join(setting(r.setting) for r in vs_single if r.by_test == 'A')}), worse at "
            f"{count(vs_single, 'by_test', 'B')}, not significantly different at "
            f"{count(vs_single, 'by_test', 'same')}; best vs best {num(dac.best_mean())} vs "
            f"{num(single.best_mean())} ({best_single.comparison.test.capitalize()}, "
            f"p = {p(best_single.comparison.p_value)}, g = {g(best_single.g)})",
            "— : of the two multilevel agents, the one the thesis dropped for its cost is the better one here", ""]


def findings_table(load: Load) -> str:
    d = load("mountaincar", SWEEPS)
    clip, trunc, single, dac = (Measured.goals(d[k]) for k in ("mc-low-step-clipped", "mc-low-step-truncated",
                                                                "mc-single", "mc-double-ac"))
    clipped, truncated, clipped_vs_truncated = figure(load, FIG_4_17)
    fig_4_17 = readings([clip.data, trunc.data, single.data], STEP_SIZES)
    with_dac = readings([dac.data, clip.data, single.data], STEP_SIZES)
    rows = [_trace(Measured.goals(d["mc-trace"])), _epsilon(Measured.goals(d["mc-epsilon"])),
            _avg_reward(Measured.goals(d["mc-avg-reward"])), _clipped(clip),
            _truncated(trunc, clip, clipped_vs_truncated),
            _multilevel_vs_single(clipped, truncated, clipped_vs_truncated, fig_4_17, clip, trunc, single),
            _curves(clip, single), _double_ac(with_dac, dac, clip, single),
            ["Conclusion (ch. 5): multilevel better on cart pole, worse on mountain car",
             "mountain car: worse, as the thesis says; cart pole: only once the type-level critic is stable (above)",
             "agrees on mountain car", ""]]
    return table(["thesis (§4.3)", "this run", "verdict", "read with intervals (below)"], rows)


def greedy(load: Load) -> str:
    """The thesis code's greedy type (always "backward") against the argmax."""
    bug = load("mountaincar-thesis-greedy", ["mc-epsilon-thesis-greedy", "mc-low-step-clipped-thesis-greedy",
                                             "mc-low-step-truncated-thesis-greedy", "mc-epsilon",
                                             "mc-low-step-clipped", "mc-low-step-truncated"])
    eps = compared("epsilon", bug["mc-epsilon-thesis-greedy"], bug["mc-epsilon"], ["epsilon"])
    steps = [compared(k, bug[f"{k}-thesis-greedy"], bug[k]) for k in ("mc-low-step-clipped", "mc-low-step-truncated")]
    with_bug = [Measured.goals(bug[k]) for k in ("mc-epsilon-thesis-greedy", "mc-low-step-clipped-thesis-greedy",
                                                 "mc-low-step-truncated-thesis-greedy")]
    trials = {t["trial_id"]: t for m in with_bug for t in m.data.trials if t["status"] == "done"}  # once each
    goals = sum(round(with_bug[0].offset + t["total_return"]) for t in trials.values())
    configs = {c["config_id"] for m in with_bug for c in m.configs()}
    reached = {c["config_id"]: (m, c) for m in with_bug for c in m.configs() if c["mean"] + m.offset > 0}
    settings = [r for c in steps for r in c.settings]
    not_worse = [(c.title, r) for c in steps for r in c.settings if r.by_test != "B"]
    argmax = {c.title: Measured.goals(bug[c.title]) for c in steps}
    once = "; ".join(f"{m.data.key} {m.setting(c)}: {round((c['mean'] + m.offset) * c['n'])} goals in {c['n']} seeds"
                     for m, c in reached.values())
    return (
        f"- **Practically no goal at all: {goals:,} in {len(trials) * with_bug[0].data.spec['steps'] / 1e9:.2f} "
        f"billion steps** ({once or 'none reached'}; "
        f"every other one of the {len(configs)} distinct configurations × 30 seeds, every ε "
        "from 0 to 0.1 and every step size, clipped and truncated, reaches none); significantly worse than the "
        f"argmax at {count(eps.settings, 'by_test', 'B')} of the {len(eps.settings)} ε and at "
        f"{count(settings, 'by_test', 'B')} of the {len(settings)} step-size settings"
        + "".join(f", all but {title.removeprefix('mc-low-step-')} {setting(r.setting)}, where the argmax's "
                  f"{argmax[title].shown(argmax[title].one(**params_of(r.setting)))} goals vary too much"
                  for title, r in not_worse) + ".")


def fixed_start(load: Load) -> str:
    """Every start at -0.5, as the thesis' code: CATV (clipped) against single-level."""
    d = load("mountaincar-fixed-start", ["mc-low-step-clipped-fixed-start", "mc-single-fixed-start",
                                         "mc-low-step-clipped", "mc-single"])
    clip, single = Measured.goals(d["mc-low-step-clipped-fixed-start"]), Measured.goals(d["mc-single-fixed-start"])
    random_clip, random_single = Measured.goals(d["mc-low-step-clipped"]), Measured.goals(d["mc-single"])
    c = compared("fixed start", d["mc-low-step-clipped-fixed-start"], d["mc-single-fixed-start"])
    zero = clip.at_zero()
    return (
        f"It changes little: CATV's best {clip.shown(clip.best())} goals ({num(random_clip.best_mean())} with random "
        f"starts), single-level's best {single.shown(single.best())} ({num(random_single.best_mean())}); single-level "
        f"better at {count(c.settings, 'by_test', 'B')} of {len(c.settings)} settings, CATV at "
        f"{count(c.settings, 'by_test', 'A')} ({'; '.join(read_as(c, 'A'))}), {count(c.settings, 'by_test', 'same')} "
        "not significant; best against best "
        f"p = {p(c.best.comparison.p_value)}, g = {num(c.best.g or 0, 1)}. "
        + (f"No CATV setting is at zero ({span(clip.means())} goals)" if not zero
           else f"{len(zero)} CATV settings are at zero")
        + ", and the mean learning curve of the best CATV configuration has no dip. So the fixed start explains "
        "neither the thesis' zero-return cells nor its dip near 400,000 steps.")


def why_catv(load: Load) -> str:
    """How far each of the thesis' three settings alone moves CATV from its floor."""
    d = load("mountaincar", ["mc-epsilon", "mc-trace", "mc-low-step-clipped"])
    eps, trace, clip = (Measured.goals(d[k]) for k in ("mc-epsilon", "mc-trace", "mc-low-step-clipped"))
    base = eps.one(epsilon=0.1)
    steps = eps.data.spec["steps"]
    first = first_goal(eps.curve(base), steps)
    reached = "never reaches the goal" if first is None else f"reaches half a goal on average by step {first:,}"
    return (
        "The thesis' other CATV sweeps all run at λ_w = 0.9375, α_w = 0.01, ε = 0.1, and\n"
        f"there CATV reaches {eps.shown(base)} goals in {steps:,} steps. Each of the three alone moves it\n"
        f"far: λ_w = 0 gives {trace.shown(trace.one(lambda_w=0, lambda_theta=0))} (mc-trace), ε = 0.01 gives "
        f"{eps.shown(eps.one(epsilon=0.01))} (mc-epsilon),\n"
        f"α_w = 0.001 gives {clip.shown(clip.one(alpha_w=0.001, alpha_theta=0.01))} (mc-low-step-clipped). "
        f"At the thesis' settings CATV\n{reached} and then almost never again (reward rate "
        f"{num(final_rate(eps.curve(base), steps), 4)} over the last 10 % of steps): it unlearns.")


BLOCKS: dict[str, Block] = {"mountaincar-table": findings_table, "mountaincar-why-catv": why_catv,
                            "mountaincar-thesis-greedy": greedy,
                            "mountaincar-fixed-start": fixed_start}
