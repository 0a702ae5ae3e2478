"""The thesis' comparisons re-read with intervals, setting by setting: the thesis' t-test
verdicts (p < 0.05, and after Holm's adjustment over a family the block names) beside the
verdicts of the 95 % bootstrap interval of the probability of improvement P(A > B)."""

from service.analysis.findings.source import Block, Compared, Load, agreeing, compared, count
from service.analysis.report import Reading


def _tally(rows: list[Reading], field: str) -> str:
    return f"A {count(rows, field, 'A')}, B {count(rows, field, 'B')}, same {count(rows, field, 'same')}"


def summary_table(comparisons: list[Compared]) -> str:
    """One line per comparison: its settings' verdicts by the t-test and by the interval."""
    lines = ["| comparison (A vs B) | t-test, p < 0.05: settings | after Holm (the comparison's own tests) | "
             "interval of P(A > B): settings | best vs best: t-test, interval | the readings agree |",
             "|---|---|---|---|---|---|"]
    for c in comparisons:
        agree = agreeing(c)
        lines.append(f"| {c.title}: {c.a} vs {c.b} | {_tally(c.settings, 'by_test')} | "
                     f"{_tally(c.settings, 'by_holm')} | {_tally(c.settings, 'by_interval')} | "
                     f"{c.best.by_test}, {c.best.by_interval} | {agree} of {len(c.rows)} |")
    return "\n".join(lines)


def detail_table(c: Compared) -> str:
    """A comparison setting by setting, both readings."""
    lines = [f"**{c.title}** ({c.a} = A, {c.b} = B; Holm over the {len(c.rows)} tests of this table):", "",
             "| setting | mean A | mean B | p | Holm p | t-test | P(A > B) [95 %] | interval |",
             "|---|---|---|---|---|---|---|---|"]
    for r in c.rows:
        t, imp = r.comparison, r.improvement
        lines.append(f"| {r.setting} | {t.mean_a:.1f} | {t.mean_b:.1f} | {t.p_value:.3g} | {r.p_holm:.3g} | "
                     f"{r.by_test} | {imp.estimate:.2f} [{imp.low:.2f}, {imp.high:.2f}] | {r.by_interval} |")
    return "\n".join(lines)


# the thesis' figures 4.9 and 4.17: multilevel (truncated, clipped) against single-level
FIG_4_9 = ("cartpole", [
    ("Truncated vs clipped (fig. 4.9)", "cp-low-step-truncated", "cp-low-step-clipped"),
    ("Truncated vs single-level (fig. 4.9)", "cp-low-step-truncated", "cp-single"),
    ("Clipped vs single-level (fig. 4.9)", "cp-low-step-clipped", "cp-single")])
FIG_4_17 = ("mountaincar", [
    ("Clipped vs single-level (fig. 4.17)", "mc-low-step-clipped", "mc-single"),
    ("Truncated vs single-level (fig. 4.17)", "mc-low-step-truncated", "mc-single"),
    ("Clipped vs truncated (fig. 4.17)", "mc-low-step-clipped", "mc-low-step-truncated")])


def figure(load: Load, which: tuple[str, list[tuple[str, str, str]]]) -> list[Compared]:
    """A figure's comparisons (title, sweep A, sweep B) from its results folder's database."""
    folder, pairs = which
    data = load(folder, sorted({k for _, a, b in pairs for k in (a, b)}))
    return [compared(title, data[a], data[b]) for title, a, b in pairs]


def figure_block(which: tuple[str, list[tuple[str, str, str]]]) -> Block:
    """A summary line per comparison, then each setting by setting."""
    def block(load: Load) -> str:
        done = figure(load, which)
        return "\n\n".join([summary_table(done), *map(detail_table, done)])
    return block
