"""The findings of docs/results/README.md cannot drift from their data: every block that
`mlsweep findings` writes is what the committed databases give now, and a block that says
something else, or that no code writes, is caught."""

import shutil
from pathlib import Path

import pytest

from service.analysis.findings import BLOCK, BLOCKS
from service.analysis.findings.measures import num, p, setting, span, value
from service.cli.local import committed_sweeps
from service.cli.main import main
from service.store.migrate import downgrade, head

RESULTS = Path(__file__).resolve().parents[2] / "docs" / "results"


def test_the_committed_findings_are_what_the_committed_databases_say():
    assert main(["findings", "--results", str(RESULTS), "--check"]) == 0
    text = (RESULTS / "README.md").read_text()
    assert all(f"<!-- findings: {name} -->" in text for name in BLOCKS)  # every block is in the README


def committed_block(name: str) -> str:
    """The committed README's block of that name, markers included."""
    return next(m.group(0) for m in BLOCK.finditer((RESULTS / "README.md").read_text()) if m.group("name") == name)


@pytest.fixture
def results(tmp_path):
    """A README of two committed blocks (cart pole's fig-4.9, mountain car's fig-4.17; the whole
    README is the first test's) beside the committed databases (linked, not copied)."""
    (tmp_path / "README.md").write_text(f"# two blocks\n\n{committed_block('fig-4.9')}\n\n"
                                        f"{committed_block('fig-4.17')}\n")
    for db in RESULTS.glob("*/mlsweep.db"):
        folder = db.parent.name
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "mlsweep.db").symlink_to(RESULTS / folder / "mlsweep.db")
    return tmp_path


def test_a_number_typed_into_a_block_is_caught_and_rewritten(results, capsys):
    readme = results / "README.md"
    text = readme.read_text()
    block = text.index("<!-- findings: fig-4.17 -->")
    row = text.index("| best: ", block)
    cell = text.index(" | ", row + 2)  # the row's first number: A's mean
    readme.write_text(text[:cell] + " | -1.0" + text[text.index(" | ", cell + 3):])
    assert main(["findings", "--results", str(results), "--check"]) == 1
    assert "differs from its databases" in capsys.readouterr().err
    assert main(["findings", "--results", str(results)]) == 0
    assert readme.read_text() == text


def test_an_unknown_block_or_a_missing_database_is_a_clear_error(results, capsys):
    readme = results / "README.md"
    readme.write_text(readme.read_text() + "\n<!-- findings: fig-9.99 -->\n<!-- /findings -->\n")
    assert main(["findings", "--results", str(results), "--check"]) == 2
    assert "no findings block named 'fig-9.99'" in capsys.readouterr().err
    readme.write_text(committed_block("fig-4.9"))
    (results / "cartpole" / "mlsweep.db").unlink()
    assert main(["findings", "--results", str(results), "--check"]) == 2
    assert "no database" in capsys.readouterr().err


def test_a_database_behind_the_migrations_is_named_not_misread(tmp_path):
    older = tmp_path / "mlsweep.db"
    shutil.copy(RESULTS / "cartpole" / "mlsweep.db", older)
    downgrade(f"sqlite:///{older}", "0003")
    with pytest.raises(LookupError, match=f"is at revision 0003, this code's is {head()}: upgrade it first"):
        committed_sweeps(older, {})


def test_the_prose_formats_numbers_as_written():
    assert num(-241.4) == "−241" and num(10440.2) == "10,440" and num(-0.99471, 4) == "−0.9947"
    assert span([-61.2, -40.4, -55.0]) == "−61 … −40" and span([14.2, 13.8]) == "14"
    assert value(0.0001) == "1e-4" and value(0.0005) == "5e-4" and value(0.001) == "0.001" and value(0) == "0"
    assert p(2.4e-09) == "2.4e-9" and p(0.2612) == "0.26"
    assert setting("alpha_w=0.0001, alpha_theta=0.01") == "α_w 1e-4, α_θ 0.01"
