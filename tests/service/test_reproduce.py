"""`mlsweep reproduce` on a tiny run writes the report with its tables and real PNG figures;
/compare agrees with SciPy."""

import contextlib
import os
import re
import signal
import sqlite3
import subprocess
import sys
import time

import pytest
from matplotlib import image
from scipy import stats as sp

from service.cli.main import main

pytestmark = pytest.mark.ray


def test_tiny_reproduction_writes_the_report(tmp_path, local_ray, capsys):
    out = tmp_path / "report"
    ids = ["cp-trace", "cp-low-step-clipped", "cp-single", "mc-trace", "mc-low-step-clipped", "mc-single"]
    assert main(["reproduce", *ids, "--seeds", "3", "--steps-scale", "0.01", "--out", str(out)]) == 0
    # what the estimates took this machine's speed to be
    assert re.search(r"^estimates for this machine: \S+, (the priors of its kind of CPU \(|no priors of its own: "
                     r"the default priors scaled by its probe, 0\.\d{4} s, \d+\.\d\d times theirs$)",
                     capsys.readouterr().err, re.MULTILINE)
    text = (out / "README.md").read_text()
    for key in ids:
        assert f"## {key}:" in text and f"![{key}]({key}-sensitivity.png)" in text
        picture = image.imread(out / f"{key}-sensitivity.png")
        assert picture.ndim == 3 and picture.shape[0] > 100 and picture.std() > 0  # a real picture
    assert "| lambda_w \\ lambda_theta | 0.9375 | 0.75 | 0 |" in text  # rows x columns, as the appendix
    assert "Goals reached" in text  # mountain car also as goals
    trials = sqlite3.connect(out / "mlsweep.db").execute("SELECT count(*), sum(seconds) FROM trial").fetchone()
    assert f"{trials[0]:,} distinct trials; their run times sum to {trials[1] / 3600:.2f} core-hours." in text
    assert re.search(r"Of 36 pairwise comparisons, \d+ are not significantly different", text)
    assert "multilevel (truncated, clipped) vs single-level" not in text  # needs the truncated sweep too
    # without it, mountain car's comparison is clipped against single-level alone
    assert "### Mountain car: multilevel (clipped) vs single-level (thesis fig. 4.17, without the truncated" in text
    assert "### Learning curves: cp-multilevel-vs-single" in text
    assert image.imread(out / "cp-multilevel-vs-single-curves.png").std() > 0



def test_compare_endpoint_agrees_with_scipy(local_ray, tmp_path):
    from tests.support import serve_in_process, wait_done

    url = f"sqlite:///{tmp_path / 'c.db'}"
    base = {"env": "cartpole", "steps": 500, "seeds": 6, "curve_points": 5}
    with serve_in_process(url) as client:
        a = client.post("/sweeps", json={**base, "name": "a", "algorithm": "catv",
                                         "grid": {"epsilon": [0.0, 0.1]}}).json()["id"]
        b = client.post("/sweeps", json={**base, "name": "b", "algorithm": "ac"}).json()["id"]
        wait_done(client.get, a)
        wait_done(client.get, b)
        out = client.get(f"/compare?sweeps={a},{b}").json()
        trials = client.get(f"/sweeps/{a}/trials").json()["trials"] + client.get(f"/sweeps/{b}/trials").json()["trials"]
    returns = {}
    for t in trials:
        returns.setdefault(t["config_id"], []).append(t["total_return"])
    assert len(out["rows"]) == 2
    for row in out["rows"] + [out["best"]]:
        x, y = returns[row["a"]], returns[row["b"]]
        assert row["p_value"] == pytest.approx(sp.ttest_ind(x, y, equal_var=row["equal_var"]).pvalue, rel=1e-12)


@pytest.mark.slow
def test_ctrl_c_stops_reproduce_at_once_and_the_same_command_resumes(tmp_path):
    out = tmp_path / "report"
    command = [sys.executable, "-m", "service.cli", "reproduce", "mc-trace", "--seeds", "3",
               "--steps-scale", "0.1", "--out", str(out)]  # ~7 s of trials: time to interrupt
    db = out / "mlsweep.db"

    def done_trials() -> dict[int, tuple[int, float]]:
        if not db.exists():
            return {}
        with contextlib.closing(sqlite3.connect(db)) as conn:
            try:
                rows = conn.execute("SELECT id, attempts, total_return FROM trial WHERE status = 'done'").fetchall()
            except sqlite3.OperationalError:  # the schema is not there yet
                return {}
        return {i: (attempts, total) for i, attempts, total in rows}

    # a terminal's Ctrl-C goes to the whole foreground group: the command and its embedded Ray
    # (SIGINT as in a terminal: a test run started in the background inherits it ignored)
    proc = subprocess.Popen(command, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 180
    while not done_trials() and time.monotonic() < deadline:
        time.sleep(0.2)
    before = done_trials()
    assert before, "no trial finished"
    assert len(before) < 27, "the run finished before the interrupt: nothing was tested"
    os.killpg(proc.pid, signal.SIGINT)
    output, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, output
    assert f"interrupted; finished trials are kept in {db}; the same command resumes" in output
    assert "Traceback" not in output

    rerun = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 0, rerun.stderr
    after = done_trials()
    assert len(after) == 27 and (out / "README.md").exists()
    assert {i: after[i] for i in before} == before  # kept as they were: not run again
