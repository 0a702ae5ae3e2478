"""The findings of ``docs/results/README.md`` written from the committed databases, so that a
number there cannot drift from its data: each block between ``<!-- findings: NAME -->`` and
``<!-- /findings -->`` is rewritten by ``mlsweep findings`` (and checked by the tests).

``intervals`` re-reads the thesis' comparisons with interval estimates; ``cartpole`` and
``mountaincar`` write the tables that set each of the thesis' findings beside this run's, and
the prose that explains them, from ``measures`` of the sweeps; ``beyond`` the comparisons of
the sweeps the thesis did not run (``next/``); ``thesis_code`` the thesis' sweeps as its own
code computes them (``thesis-code/``); ``ablation`` which of the thesis code's departures
made its numbers (``thesis-code-ablation/``).
"""

import re
from pathlib import Path

from service.analysis.findings import ablation, beyond, cartpole, mountaincar, thesis_code
from service.analysis.findings.intervals import FIG_4_9, FIG_4_17, figure_block
from service.analysis.findings.source import Block, Load, cached

BLOCK = re.compile(r"(<!-- findings: (?P<name>[\w.-]+) -->\n)(?P<body>.*?)(<!-- /findings -->)", re.S)

BLOCKS: dict[str, Block] = {
    "fig-4.9": figure_block(FIG_4_9),
    "fig-4.17": figure_block(FIG_4_17),
    **cartpole.BLOCKS,
    **mountaincar.BLOCKS,
    **beyond.BLOCKS,
    **thesis_code.BLOCKS,
    **ablation.BLOCKS,
}


def rewrite(readme: Path, load: Load, blocks: dict[str, Block] = BLOCKS) -> str:
    """The README with every findings block written afresh (an unknown block name is an error)."""
    text = readme.read_text()
    load = cached(load)

    def one(m: re.Match[str]) -> str:
        name = m.group("name")
        if name not in blocks:
            raise KeyError(f"{readme}: no findings block named {name!r}; known: {', '.join(sorted(blocks))}")
        return f"{m.group(1)}{blocks[name](load)}\n{m.group(4)}"

    return BLOCK.sub(one, text)
