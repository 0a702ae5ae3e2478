"""Beyond the thesis (``next/``): its comparison protocol on two new problems, and the two type
choosers its conclusion proposes beside its own versions, each comparison setting by setting over
the 4 x 4 step-size grid and best against best, read by the t-test (p < 0.05, and after Holm's
adjustment over the comparison's 17 tests) and by the interval of P(A > B)."""

from service.analysis.findings.measures import Measured, g, num, p, table
from service.analysis.findings.source import Block, Compared, Load, compared, count
from service.analysis.report import NO_TEST

FOLDER = "next"


def _tally(c: Compared, verdict: str) -> str:
    return " / ".join(str(count(c.settings, field, verdict)) for field in ("by_test", "by_holm", "by_interval"))


def _best(m: Measured, digits: int) -> str:
    return f"{m.shown(m.best(), digits)} ({m.setting(m.best())})"


def _row(c: Compared, a: Measured, b: Measured, digits: int) -> list[str]:
    best = c.best
    imp = best.improvement
    return [f"{c.title}: {c.a} vs {c.b}", _tally(c, "A"), _tally(c, "B"), _best(a, digits), _best(b, digits),
            f"{best.comparison.test}, p = {p(best.comparison.p_value)}, g = {g(best.g)}",
            f"{num(imp.estimate or 0, 2)} [{num(imp.low or 0, 2)}, {num(imp.high or 0, 2)}]"]


HEADER = ["comparison (A vs B)", "settings A better: t-test / Holm / interval",
          "settings B better: t-test / Holm / interval", "best A (mean ± se)", "best B (mean ± se)",
          "best vs best", "P(A > B), best vs best [95 %]"]


def versus(pairs: list[tuple[str, str, str]], goals: bool = False, digits: int = 0) -> Block:
    """A comparison table of ``next/``'s sweeps; ``goals``: quoted as goals (steps + return)."""
    def block(load: Load) -> str:
        data = load(FOLDER, sorted({k for _, a, b in pairs for k in (a, b)}))
        measured = {k: (Measured.goals(d) if goals else Measured(d)) for k, d in data.items()}
        comparisons = [compared(title, data[a], data[b]) for title, a, b in pairs]
        rows = [_row(c, measured[c.a], measured[c.b], digits) for c in comparisons]
        return "\n".join([table(HEADER, rows), *_untested(comparisons)])
    return block


def _untested(comparisons: list[Compared]) -> list[str]:
    """A line on the settings that have no t-test (a diverged run), where there are any."""
    counts = [(c, count(c.settings, "by_test", NO_TEST)) for c in comparisons]
    said = [f"{n} of {len(c.settings)} ({c.a} vs {c.b})" for c, n in counts if n]
    if not said:
        return []
    return ["", f"Settings with no t-test, where a run diverged: {'; '.join(said)}; the interval of P(A > B) "
            "reads them, a diverged run ranked below every finite one."]


def _against_single(problem: str, prefix: str) -> list[tuple[str, str, str]]:
    return [(f"{problem}, {name}", f"{prefix}-{sweep}", f"{prefix}-single")
            for name, sweep in (("CATV clipped", "catv-clipped"), ("CATV truncated", "catv-truncated"),
                                ("double actor-critic", "double-ac"))]


BLOCKS: dict[str, Block] = {
    "next-pendulum": versus([*_against_single("Pendulum", "pd"),
                             ("Pendulum, CATV clipped with SARSA over types", "pd-catv-clipped-chosen", "pd-single"),
                             ("Pendulum, SARSA over types", "pd-catv-clipped-chosen", "pd-catv-clipped")]),
    "next-acrobot": versus(_against_single("Acrobot", "acro"), goals=True),
    "next-choosers-cartpole": versus([
        ("Cart pole, one critic for both levels", "cp-low-step-shared-critic", "cp-low-step-clipped"),
        ("Cart pole, SARSA over types", "cp-low-step-catv-chosen", "cp-low-step-catv")], digits=1),
    "next-choosers-mountaincar": versus([
        ("Mountain car, one critic for both levels", "mc-double-ac-shared-critic", "mc-double-ac"),
        ("Mountain car, SARSA over types", "mc-low-step-clipped-chosen", "mc-low-step-clipped")], goals=True),
}
