"""The findings of ``docs/results/README.md`` written from the committed databases, so that a
number there cannot drift from its data: each block between ``<!-- findings: NAME -->`` and
``<!-- /findings -->`` is rewritten by ``mlsweep findings`` (and checked by the tests).

A block re-reads one of the thesis' comparisons setting by setting: the thesis' t-test
verdicts (p < 0.05, and after Holm's adjustment over a family the block names) beside the
verdicts of the 95 % bootstrap interval of the probability of improvement P(A > B).
"""

import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from service.analysis.report import Reading, SweepData, readings

BLOCK = re.compile(r"(<!-- findings: (?P<name>[\w.-]+) -->\n)(?P<body>.*?)(<!-- /findings -->)", re.S)


Load = Callable[[str, list[str]], dict[str, SweepData]]  # (results subfolder, spec ids) -> their sweeps
Block = Callable[[Load], str]  # a block's text from the sweeps it loads


def _count(rows: list[Reading], field: str, verdict: str) -> int:
    return sum(1 for r in rows if getattr(r, field) == verdict)


@dataclass(frozen=True)
class Compared:
    title: str
    a: str
    b: str
    rows: list[Reading]  # the settings, then best against best


def compared(title: str, a: SweepData, b: SweepData, keys: list[str]) -> Compared:
    return Compared(title, a.key, b.key, readings([a, b], keys))


def _tally(rows: list[Reading], field: str) -> str:
    return f"A {_count(rows, field, 'A')}, B {_count(rows, field, 'B')}, same {_count(rows, field, 'same')}"


def summary_table(comparisons: list[Compared]) -> str:
    """One line per comparison: its settings' verdicts by the t-test and by the interval."""
    lines = ["| comparison (A vs B) | t-test, p < 0.05: settings | after Holm (the comparison's own tests) | "
             "interval of P(A > B): settings | best vs best: t-test, interval | the readings agree |",
             "|---|---|---|---|---|---|"]
    for c in comparisons:
        settings, best = c.rows[:-1], c.rows[-1]
        agree = sum(1 for r in c.rows if r.by_test == r.by_interval)
        lines.append(f"| {c.title}: {c.a} vs {c.b} | {_tally(settings, 'by_test')} | {_tally(settings, 'by_holm')} | "
                     f"{_tally(settings, 'by_interval')} | {best.by_test}, {best.by_interval} | "
                     f"{agree} of {len(c.rows)} |")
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


def _pairs(folder: str, pairs: list[tuple[str, str, str]]) -> Block:
    """Comparisons (title, sweep A, sweep B) of one results folder's database: a summary line
    each, then each setting by setting."""
    def block(load: Load) -> str:
        data = load(folder, sorted({k for _, a, b in pairs for k in (a, b)}))
        done = [compared(title, data[a], data[b], ["alpha_w", "alpha_theta"]) for title, a, b in pairs]
        return "\n\n".join([summary_table(done), *map(detail_table, done)])
    return block


# the thesis' figures 4.9 and 4.17: multilevel (truncated, clipped) against single-level
BLOCKS: dict[str, Block] = {
    "fig-4.9": _pairs("cartpole", [
        ("Truncated vs clipped (fig. 4.9)", "cp-low-step-truncated", "cp-low-step-clipped"),
        ("Truncated vs single-level (fig. 4.9)", "cp-low-step-truncated", "cp-single"),
        ("Clipped vs single-level (fig. 4.9)", "cp-low-step-clipped", "cp-single")]),
    "fig-4.17": _pairs("mountaincar", [
        ("Clipped vs single-level (fig. 4.17)", "mc-low-step-clipped", "mc-single"),
        ("Truncated vs single-level (fig. 4.17)", "mc-low-step-truncated", "mc-single"),
        ("Clipped vs truncated (fig. 4.17)", "mc-low-step-clipped", "mc-low-step-truncated")]),
}


def rewrite(readme: Path, load: Load, blocks: dict[str, Block] = BLOCKS) -> str:
    """The README with every findings block written afresh (an unknown block name is an error)."""
    text = readme.read_text()

    def one(m: re.Match[str]) -> str:
        name = m.group("name")
        if name not in blocks:
            raise KeyError(f"{readme}: no findings block named {name!r}; known: {', '.join(sorted(blocks))}")
        return f"{m.group(1)}{blocks[name](load)}\n{m.group(4)}"

    return BLOCK.sub(one, text)
