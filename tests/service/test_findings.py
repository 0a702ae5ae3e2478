"""The findings of docs/results/README.md cannot drift from their data: every block that
`mlsweep findings` writes is what the committed databases give now, and a block that says
something else, or that no code writes, is caught."""

import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from service.analysis.findings import BLOCK, BLOCKS, ablation, thesis_code
from service.analysis.findings.ablation import read_gaps
from service.analysis.findings.measures import Measured, num, p, setting, span, value
from service.analysis.report import SweepData
from service.cli.local import committed_sweeps
from service.cli.main import committed_load, main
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


def test_a_row_of_a_long_run_shows_once_its_sweeps_are_finished_and_the_rest_are_named():
    def load(folder: str, keys: list[str]) -> dict[str, SweepData]:
        found = committed_load(RESULTS)(folder, keys)
        avg = found["mc-avg-reward"]  # finished; one of its configurations a seed short
        configs = [{**c, "n": c["n"] - 1} if i == 0 else c for i, c in enumerate(avg.configs)]
        return {**found, "mc-avg-reward": replace(avg, configs=configs)}
    text = thesis_code.mountaincar_table(load)
    assert "ε of CATV (fig. 4.12)" in text and "Average-reward step (fig. 4.13)" not in text
    assert "Not yet finished: " in text and "mc-avg-reward (269 of 270 trials)" in text
    assert "mc-epsilon (" not in text


def test_the_code_rows_verdicts_are_read_from_the_counts_not_typed():
    """Fed a correct agent's sweeps (``mountaincar/``), which do not show the thesis' counts, every row of
    the code's mountain car table that judges by counts says so."""
    d = {k: Measured.goals(v) for k, v in committed_load(RESULTS)("mountaincar", [
        "mc-trace", "mc-low-step-clipped", "mc-low-step-truncated", "mc-single"]).items()}
    rows = [thesis_code._mc_trace(d["mc-trace"]), thesis_code._mc_clipped(d["mc-low-step-clipped"]),
            thesis_code._mc_truncated(d["mc-low-step-truncated"]),
            thesis_code._mc_multilevel(d["mc-low-step-clipped"], d["mc-low-step-truncated"], d["mc-single"])]
    assert all("differs on " in verdict and not verdict.startswith("agrees, on every") for _, _, verdict in rows)
    assert "0 of 16 settings at no goal" in rows[2][1]  # correct truncated CATV reaches the goal everywhere
    # its seeds fall and recover too, but not all of them, nor all near 400,000 steps: the mean curve has no dip
    _, reading, verdict = thesis_code._mc_curves(d["mc-low-step-clipped"], d["mc-single"])
    assert verdict.startswith("disagrees on the dip") and "in the 28 seeds that fall" in reading


def _dipping(key: str, switch: str, depths: list[float]) -> SweepData:
    """A mountain car sweep of ``switch`` as the code and off (or, ``switch`` empty, every switch off),
    30 seeds a configuration, each trial's goals per 1,000 steps rising to 40, falling by its depth
    and back (``depths``: the first configuration's, then the second's, in turn)."""
    rng = np.random.default_rng(len(key))
    values = [True, False] if switch else [False]
    configs = [{"config_id": i, "params": {switch or "all": v}, "n": 30, "mean": -19_500.0, "se": 1.0}
               for i, v in enumerate(values)]
    trials, curves = [], {}
    for i, depth in enumerate(depths[:len(values)]):
        for seed in range(30):
            goals = [0, 10, 20, 40, 40 - depth * rng.uniform(0.8, 1.0), 40, 40] + [40] * 13
            rewards = -np.ones(20_000)
            for k, n in enumerate(goals):
                rewards[k * 1000:k * 1000 + round(n)] = 0.0
            tid = 100 * i + seed
            trials.append({"trial_id": tid, "config_id": i, "status": "done"})
            curves[tid] = np.cumsum(rewards)[np.arange(1, 201) * 100 - 1] / (np.arange(1, 201) * 100)
    spec = {"steps": 20_000, "grid": {switch or "all": values}}
    return SweepData(key, 0, spec, configs, {"rows": []}, [], trials, curves)


def test_a_departure_makes_a_dip_only_by_changing_the_trials_depths_significantly():
    sweeps = {"d-flat": _dipping("d-flat", "flat", [30, 0]), "d-noise": _dipping("d-noise", "noise", [30, 30]),
              "d-all-off": _dipping("d-all-off", "", [0])}
    text = ablation.dips("d", ["flat", "noise"])(lambda folder, keys: {k: sweeps[k] for k in keys})
    lead, _, _, _, flat, noise = text.splitlines()
    assert "1 of 2 change the depth significantly" in lead and "`flat` by −" in lead and "`noise` by" not in lead
    assert flat.startswith("| `flat` | 0.0 ± 0.0 |")
    assert flat.endswith("| yes | none of 30 trials falls | 500.0 ± 1.0 |")  # goals: steps + return
    assert noise.startswith("| `noise` |") and "the goals per 1,000 steps" in lead
    assert "(30 of 30 trials fall, starting at step 4,000; goals 500.0 ± 1.0)" in lead  # as the code
    row = ablation.summary([ablation.Finding("a dip", "none", "d", ["flat", "noise"], [], dip=True)])(
        lambda folder, keys: {k: sweeps[k] for k in keys}).splitlines()[-1]
    assert "| depth 2" in row and " / 0.0 ± 0.0 | `flat` (depth 2" in row and "`noise`" not in row


def test_a_departure_turned_on_beside_others_makes_a_dip_only_by_deepening_it_significantly():
    sweeps = {"d-flat": _dipping("d-flat", "flat", [30, 0]), "d-all-off": _dipping("d-all-off", "", [0]),
              "dwith-deep": _dipping("dwith-deep", "deep", [30, 0]),
              "dwith-shallow": _dipping("dwith-shallow", "shallow", [0, 30]),
              "dwith-noise": _dipping("dwith-noise", "noise", [30, 30])}

    def load(folder, keys):
        return {k: sweeps[k] for k in keys}
    text = ablation.dip_with("d", "deep", ("a", "b"))(load)
    assert text.startswith("Every switch off but `a` and `b`: with `deep` off, the deepest fall and recovery "
                           "0.0 ± 0.0 (none of 30 trials falls; goals 500.0 ± 1.0); with it on, 2")
    assert "(30 of 30 trials fall, starting at step 4,000; goals 500.0 ± 1.0)" in text  # the fifth of twenty stretches
    assert [ablation.read_dip_with(load, "d", s).makes() for s in ("deep", "shallow", "noise")] == [True, False, False]
    row = ablation.summary([ablation.Finding("a dip", "none", "d", ["flat"], ["deep", "shallow", "noise"], dip=True,
                                             together=("a", "b"))])(load).splitlines()[-1]
    assert "| `deep` with `a` and `b` (depth 0.0 ± 0.0 → 2" in row and row.endswith(") |")
    assert "`shallow`" not in row and "`noise`" not in row


def _two_settings(key: str, first: float, second: float, se: float = 2.0) -> SweepData:
    """A sweep of a cell of two settings of lambda_w, 30 seeds each, with its own test."""
    configs = [{"config_id": i, "params": {"lambda_w": lw}, "n": 30, "mean": m, "sd": se * 30 ** 0.5, "se": se,
                "diverged": 0} for i, (lw, m) in enumerate([(0.9, first), (0.7, second)])]
    row = {"a": 0, "b": 1, "test": "welch", "p_value": 0.5, "significant": False}
    return SweepData(key, 0, {"grid": {"lambda_w": [0.9, 0.7]}}, configs, {"rows": [row]}, [], [])


def test_a_departure_makes_a_gap_only_by_moving_it_significantly_towards_every_switch_off():
    sweeps = {"c-code": _two_settings("c-code", -40, -41), "c-all-off": _two_settings("c-all-off", -240, -50),
              "c-towards": _two_settings("c-towards", -200, -45), "c-away": _two_settings("c-away", -40, -120),
              "c-noise": _two_settings("c-noise", -42, -40)}
    cell = read_gaps(lambda folder, keys: {k: sweeps[k] for k in keys}, "c", "lambda_w", ["away", "noise", "towards"])
    assert (cell.code.size, cell.every_off.size, cell.alone["towards"].gap.size) == (-1, 190, 155)
    assert cell.makers() == ["towards"]
    change = cell.alone["towards"].test  # (-45 + 200) - (-41 + 40), four standard errors of 2
    assert change.estimate == 156 and change.se == pytest.approx(4.0)
    assert not cell.towards("away") and cell.alone["away"].holm < 0.05  # significant, but away
