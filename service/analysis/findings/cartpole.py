"""The thesis' cart pole findings (§4.2) beside this run's, and why the multilevel agent loses
at the thesis' settings: every figure read from ``cartpole/`` and ``extra/``; the thesis'
claims and the verdicts are the text's judgement, written here once."""

from service.analysis.findings.intervals import FIG_4_9, figure
from service.analysis.findings.measures import Measured, g, num, p, same, setting, significant, span, table
from service.analysis.findings.source import LOW_EPSILON, STEP_SIZES, Block, Compared, Load, count, read_as
from service.analysis.report import Reading, readings

SWEEPS = ["cp-trace", "cp-high-step", "cp-avg-reward", "cp-epsilon", "cp-low-step-truncated",
          "cp-low-step-clipped", "cp-single"]
STABLE = "cp-low-step-stable-type-critic"  # extra/: cp-low-step (clipped) with alpha_w_hat 1e-4

# the thesis' claims, as its text states them (the other results folders read them too)
TRACE = "Trace decays (fig. 4.2): 9 of 36 pairs not significant, all pairs with the same λ_θ; λ_w matters, λ_θ does not"
TYPE_STEPS = ("Type-level step sizes (fig. 4.3): 52 of 120 significant, mostly α̂_w = 0.1 against the rest; "
              "\"not very sensitive\"")
AVG_REWARD = "Average-reward step (fig. 4.4): 34 of 36 significant, high sensitivity, peak at α_r = 0.05"
EPSILON = "ε of CATV (fig. 4.5): 13 of 28 significant, ε 0.05 and 0.1 differ from all, the rest alike"
LOW_STEPS = "Low-level step sizes (fig. 4.6): the actor step matters, the critic only at small actor steps"
TRUNCATED_VS_CLIPPED = "Truncated vs clipped never significant (fig. 4.9)"
MULTILEVEL = "Multilevel beats single-level at every setting but one, and best against best (fig. 4.9)"


def _listed(settings: list[str]) -> str:
    return "; ".join(settings) if settings else "none"


def _trace(m: Measured) -> list[str]:
    ns = same(m.pairs())
    low = (0.75, 0)
    return [TRACE,
            f"{len(ns)} of {len(m.pairs())} pairs not significant ({m.sharing(ns, 'lambda_theta')} of them with the "
            f"same λ_θ). λ_w = 0.9375 is the worst critic decay ({span(m.means(lambda_w=0.9375))} whatever λ_θ); "
            f"λ_w 0.75 and 0 with λ_θ 0.75 or 0 reach {span(m.means(lambda_w=low, lambda_theta=low))} — but λ_θ "
            f"matters as much: λ_θ = 0.9375 is far worse there ({span(m.means(lambda_w=low, lambda_theta=0.9375))})",
            "disagrees: both decays matter", ""]


def _type_steps(m: Measured) -> list[str]:
    best = m.best()
    return [TYPE_STEPS,
            f"{len(significant(m.pairs()))} of {len(m.pairs())} significant; α̂_w decides: 1e-4 gives "
            f"{span(m.means(alpha_w_hat=1e-4))} (the best, {num(m.best_mean())}, at {m.setting(best)}), 1e-3 gives "
            f"{span(m.means(alpha_w_hat=1e-3))}, 0.01 and 0.1 give {span(m.means(alpha_w_hat=(0.01, 0.1)))} "
            "whatever α̂_θ",
            "disagrees: very sensitive to α̂_w", ""]


def _avg_reward(m: Measured) -> list[str]:
    top = sorted(m.configs(), key=lambda c: -c["mean"])[:3]
    return [AVG_REWARD,
            f"{len(significant(m.pairs()))} of {len(m.pairs())} significant; all within {span(m.means())}; the "
            "three best: " + ", ".join(f"{m.setting(c)} ({num(c['mean'])})" for c in top),
            "disagrees on the sensitivity; the peak's place roughly agrees", ""]


def epsilon_reading(m: Measured, digits: int = 0) -> str:
    """How ε 0.1 and 0.05 differ from the ε ≤ 0.01 of a cart pole ε sweep, and those from each other."""
    high = [(e, m.pairs({"epsilon": e}, {"epsilon": LOW_EPSILON})) for e in (0.1, 0.05)]
    return (f"{len(significant(m.pairs()))} of {len(m.pairs())} significant; "
            + " and ".join(f"ε {e} ({num(m.mean(epsilon=e), digits)}) differs from {len(significant(rows))} of the "
                           f"{len(rows)} ε ≤ 0.01" for e, rows in high)
            + f"; ε ≤ 0.01 alike ({span(m.means(epsilon=LOW_EPSILON), digits)}; "
            f"{len(same(m.pairs({'epsilon': LOW_EPSILON})))} of their {len(m.pairs({'epsilon': LOW_EPSILON}))} pairs "
            "not significant)")


def _epsilon(m: Measured) -> list[str]:
    return [EPSILON, epsilon_reading(m), "agrees", ""]


def _low_steps(truncated: Measured, clipped: Measured) -> list[str]:
    return [LOW_STEPS,
            f"truncated: {len(same(truncated.pairs()))} of {len(truncated.pairs())} pairs not significant, all "
            f"within {span(truncated.means())}; clipped: {len(same(clipped.pairs()))} of {len(clipped.pairs())} not "
            f"significant, within {span(clipped.means())}",
            "disagrees: hardly any effect at the default type level", ""]


def _truncated_vs_clipped(c: Compared) -> list[str]:
    sig = [f"{setting(r.setting)}: {'truncated' if r.by_test == 'A' else 'clipped'} better"
           for r in c.settings if r.by_test != "same"]
    holds = count(c.settings, "by_interval", "same")
    return [TRUNCATED_VS_CLIPPED,
            f"{len(sig)} of {len(c.settings)} settings significant at p < 0.05 ({_listed(sig)}), "
            f"{len(c.settings) - count(c.settings, 'by_holm', 'same')} after Holm's adjustment (over the "
            f"{len(c.rows)} tests of truncated against clipped); best vs best p = {p(c.best.comparison.p_value)}",
            "agrees",
            f"agrees: the interval of P(truncated > clipped) holds ½ at {holds} of {len(c.settings)} settings"
            + (" and best against best" if c.best.by_interval == "same" else "")]


def _multilevel_vs_single(truncated: Compared, clipped: Compared, three: list[Reading], stable: Compared,
                          single: Measured, trunc: Measured, clip: Measured) -> list[str]:
    holm51 = next(r.p_holm for r in three if r.setting.startswith("best") and (r.a, r.b) == (clip.data.key,
                                                                                               single.data.key))
    tb, cb = truncated.best, clipped.best
    wins = [f"{s} ({name})" for name, c in (("truncated", truncated), ("clipped", clipped)) for s in read_as(c, "A")]
    stable_better = count(stable.settings, "by_test", "A")
    return [MULTILEVEL,
            f"no significant difference at {count(clipped.settings, 'by_test', 'same')} of {len(clipped.settings)} "
            f"settings (clipped) and {count(truncated.settings, 'by_test', 'same')} of {len(truncated.settings)} "
            f"(truncated); where there is one **single-level is better**: clipped at {_listed(read_as(clipped, 'B'))}; "
            f"truncated at {_listed(read_as(truncated, 'B'))}; multilevel better at {_listed(wins)}; best vs best: "
            f"single-level {single.shown(single.best(), 1)} against {trunc.shown(trunc.best(), 1)} (truncated, "
            f"p = {p(tb.comparison.p_value)}, g = {g(tb.g)}) and {clip.shown(clip.best(), 1)} (clipped, "
            f"p = {p(cb.comparison.p_value)}, g = {g(cb.g)}; Holm {p(cb.p_holm)} over the {len(clipped.rows)} tests "
            f"of clipped against single-level, {p(holm51)} over the {len(three)} of the cart pole report's "
            "three-sweep table)",
            "disagrees at the thesis' type-level settings; **agrees** once the type-level critic is stable "
            f"(α̂_w = 1e-4: better at {stable_better} of {len(stable.settings)} settings) — see below",
            "disagrees more: the interval finds single-level better at "
            f"{count(truncated.settings, 'by_interval', 'B')} settings (truncated) and "
            f"{count(clipped.settings, 'by_interval', 'B')} (clipped), the t-test at "
            f"{count(truncated.settings, 'by_test', 'B')} and {count(clipped.settings, 'by_test', 'B')}; multilevel "
            f"better at {count(truncated.settings + clipped.settings, 'by_interval', 'A')} by the interval; best "
            f"against best {'single-level' if tb.by_interval == cb.by_interval == 'B' else 'mixed'}"]


def findings_table(load: Load) -> str:
    d = load("cartpole", SWEEPS)
    trunc, clip, single = (Measured(d[k]) for k in ("cp-low-step-truncated", "cp-low-step-clipped", "cp-single"))
    truncated_vs_clipped, truncated, clipped = figure(load, FIG_4_9)
    three = readings([trunc.data, clip.data, single.data], STEP_SIZES)
    rows = [_trace(Measured(d["cp-trace"])), _type_steps(Measured(d["cp-high-step"])),
            _avg_reward(Measured(d["cp-avg-reward"])), _epsilon(Measured(d["cp-epsilon"])),
            _low_steps(trunc, clip), _truncated_vs_clipped(truncated_vs_clipped),
            _multilevel_vs_single(truncated, clipped, three, stable_comparison(load), single, trunc, clip)]
    return table(["thesis (§4.2)", "this run", "verdict", "read with intervals (below)"], rows)


def stable_comparison(load: Load) -> Compared:
    extra = load("extra", [STABLE, "cp-single"])
    return Compared("stable type-level critic vs single-level", STABLE, "cp-single",
                    readings([extra[STABLE], extra["cp-single"]], STEP_SIZES))


def why(load: Load) -> str:
    """Why the multilevel agent loses at the thesis' type-level step sizes, and wins below them."""
    d = load("cartpole", ["cp-single", "cp-high-step", "cp-trace"])
    single, high, trace = Measured(d["cp-single"]), Measured(d["cp-high-step"]), Measured(d["cp-trace"])
    extra = load("extra", [STABLE, "cp-single"])
    stable, extra_single = Measured(extra[STABLE]), Measured(extra["cp-single"])
    c = stable_comparison(load)
    small = single.means(alpha_w=(0.0001, 0.001), alpha_theta=(0.0001, 0.001))
    return (
        "The type level of `double_ac` uses the tiles as *binary* features (as the thesis' text and\n"
        "code do): its step sizes are per feature, so with 641 active features its critic's effective\n"
        "step is 641 α̂_w, and with λ_w = 0.9375 the trace sums up to ~16 visits of a tile — an effective\n"
        "step near 10 at the thesis' α̂_w = 0.001. Such a type-level critic cannot settle, its TD error\n"
        "drives the type actor, and the whole agent stays near the untrained policy (single-level `ac`\n"
        f"with both step sizes ≤ 0.001, i.e. no learning, gets {span(small)} per 10,000 steps).\n"
        "The two sweeps that touch this point agree: lowering α̂_w from 0.001 to 1e-4 (cp-high-step, at the\n"
        f"thesis' α̂_θ 0.01) takes `double_ac` from {num(high.mean(alpha_w_hat=0.001, alpha_theta_hat=0.01))} to "
        f"{num(high.mean(alpha_w_hat=0.0001, alpha_theta_hat=0.01))} — better than any single-level\n"
        f"configuration ({num(single.best_mean())} at best) — and the λ_w sweep shows the same cliff (λ_w "
        "0.75 or 0 shrink the\n"
        f"trace sum to 4 or 1 and reach {span(trace.means(lambda_w=(0.75, 0), lambda_theta=(0.75, 0)))} at "
        "λ_θ ≤ 0.75).\n\n"
        "The sweep in [`extra/`](extra/README.md) (`specs/extra/`) repeats cp-low-step (clipped) with\n"
        "α̂_w = 1e-4 beside cp-single. With a type-level critic that can settle, **the thesis' finding\n"
        "holds, and strongly**: the multilevel agent gets "
        f"{span(stable.means())} per 10,000 steps against {span(extra_single.means())} for single-level\n"
        f"actor-critic, significantly better at {count(c.settings, 'by_test', 'A')} of {len(c.settings)} "
        f"step-size settings ({count(c.settings, 'by_holm', 'A')} also after Holm's adjustment over the "
        f"{len(c.rows)} tests of that comparison), and best against best {stable.shown(stable.best(), 1)} vs "
        f"{extra_single.shown(extra_single.best(), 1)}\n"
        f"({c.best.comparison.test.capitalize()}, p = {p(c.best.comparison.p_value)}, Hedges' g = "
        f"{num(c.best.g or 0, 1)}). So on cart pole, multilevel action selection helps — but the type-level\n"
        "step sizes the thesis reports are not the ones that show it in a correct implementation; the\n"
        "thesis' own code (with its bugs, e.g. the unchosen actor relearning a stale sample) must have\n"
        "behaved differently at α̂_w = 0.001.")


BLOCKS: dict[str, Block] = {"cartpole-table": findings_table, "cartpole-why": why}
