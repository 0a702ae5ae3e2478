"""The README's first sweep shows what `mlsweep submit specs/thesis/cp-trace.json --wait` prints with
this code: its table and its line of significance are those of the committed cart pole database's
cp-trace sweep (which `mlsweep reproduce` computed with this code, `docs/results/README.md`), printed
by the command's own ``print_results``.  The README's example had gone stale once, when the trials
were computed again."""

import re
from contextlib import closing
from pathlib import Path

from service.cli.local import LocalService, committed_sweeps
from service.cli.main import print_results
from service.settings import Settings
from service.store.engine import Store

ROOT = Path(__file__).resolve().parents[2]
DB = ROOT / "docs" / "results" / "cartpole" / "mlsweep.db"
COMMAND = "$ .venv/bin/mlsweep submit specs/thesis/cp-trace.json --wait"


def readme_table() -> str:
    """What the README's example prints after the progress bar, up to the end of its block."""
    text = (ROOT / "README.md").read_text()
    block = text[text.index(COMMAND):]
    block = block[:block.index("```")]
    return re.split(r"^\[#+\] .*\n", block, maxsplit=1, flags=re.MULTILINE)[1]


def test_the_readme_shows_the_table_that_cp_trace_prints(capsys):
    sweep_id = committed_sweeps(DB, {"cp-trace": ROOT / "specs" / "thesis" / "cp-trace.json"})["cp-trace"].sweep_id
    with closing(Store.open(f"sqlite:///{DB}", pool_size=1)) as store:
        print_results(LocalService(store, Settings(db=f"sqlite:///{DB}")), sweep_id, 0.05)
    assert capsys.readouterr().out == readme_table()
