"""The command line against a real `mlsweep serve`: submit from JSON, YAML and stdin (with
--wait, and its exit codes), status, results --alpha, the token sent from the environment,
reproduce --url with repeated --specs, the CSV export against the trials run again here, and
migrate --wait giving up on a database that never answers."""

import csv
import io
import json

import httpx
import pytest

import core
from service.cli.main import main
from tests.support import free_port, kill_group, start_service

pytestmark = pytest.mark.ray
SPEC = {"name": "cli", "env": "cartpole", "algorithm": "ac", "steps": 400, "seeds": 3,
        "grid": {"alpha_w": [0.01, 0.1]}, "curve_points": 4}
TOKEN = "cli-token-5d1e"


@pytest.fixture(scope="module")
def service(tmp_path_factory):
    db = f"sqlite:///{tmp_path_factory.mktemp('cli') / 'cli.db'}"
    proc, url = start_service(db, free_port(), env={"MLSWEEP_API_TOKEN": TOKEN})
    yield url
    kill_group(proc)


def test_submit_json_with_wait_prints_the_table_and_exits_0(service, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("MLSWEEP_API_TOKEN", TOKEN)
    path = tmp_path / "spec.json"
    path.write_text(json.dumps(SPEC))
    assert main(["submit", str(path), "--url", service, "--wait"]) == 0
    out = capsys.readouterr().out
    assert "2 configurations, 6 trials" in out and "alpha_w" in out
    assert "of 1 pairwise comparisons (alpha 0.05)" in out


def test_submit_yaml_and_stdin(service, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("MLSWEEP_API_TOKEN", TOKEN)
    path = tmp_path / "spec.yaml"
    path.write_text("name: from yaml\nenv: cartpole\nalgorithm: ac\nsteps: 300\nseeds: 2\ncurve_points: 3\n"
                    "grid:\n  alpha_w: [0.01, 0.1]\n")
    assert main(["submit", str(path), "--url", service, "--wait"]) == 0
    assert "2 configurations, 4 trials" in capsys.readouterr().out
    monkeypatch.setattr("sys.stdin", io.StringIO(json.dumps({**SPEC, "name": "from stdin", "seeds": 1})))
    assert main(["submit", "-", "--url", service]) == 0
    created = capsys.readouterr().out
    assert "2 configurations, 2 trials" in created
    sweep_id = created.split()[1].rstrip(":")
    assert main(["status", sweep_id, "--url", service]) == 0
    assert "'from stdin'" in capsys.readouterr().out


def test_results_with_alpha(service, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("MLSWEEP_API_TOKEN", TOKEN)
    path = tmp_path / "spec.json"
    path.write_text(json.dumps({**SPEC, "name": "alpha"}))
    assert main(["submit", str(path), "--url", service, "--wait"]) == 0
    sweep_id = capsys.readouterr().out.split()[1].rstrip(":")
    assert main(["results", sweep_id, "--url", service, "--alpha", "0.5"]) == 0
    assert "(alpha 0.5)" in capsys.readouterr().out


def test_without_the_token_a_write_is_refused_with_exit_2(service, tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("MLSWEEP_API_TOKEN", raising=False)
    path = tmp_path / "spec.json"
    path.write_text(json.dumps(SPEC))
    assert main(["submit", str(path), "--url", service]) == 2
    assert "HTTP 401" in capsys.readouterr().err
    monkeypatch.setenv("MLSWEEP_API_TOKEN", TOKEN)
    path.write_text(json.dumps({**SPEC, "steps": 0}))
    assert main(["submit", str(path), "--url", service]) == 2  # refused by the service: bad input
    assert "HTTP 422" in capsys.readouterr().err


def test_the_csv_export_holds_what_the_trials_compute(service, tmp_path, capsys, monkeypatch):
    """Every row of a finished sweep's CSV: its parameters as columns, and the return and
    event count that run_trial gives for that configuration and seed, run again in this process."""
    monkeypatch.setenv("MLSWEEP_API_TOKEN", TOKEN)
    path = tmp_path / "spec.json"
    path.write_text(json.dumps({**SPEC, "name": "csv", "grid": {"alpha_w": [0.01, 0.1], "lambda_w": [0.0, 0.5]}}))
    assert main(["submit", str(path), "--url", service, "--wait"]) == 0
    sweep_id = capsys.readouterr().out.split()[1].rstrip(":")
    r = httpx.get(f"{service}/sweeps/{sweep_id}/trials?format=csv", headers={"Authorization": f"Bearer {TOKEN}"})
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 4 * 3 and {(r["alpha_w"], r["lambda_w"]) for r in rows} == {
        (a, b) for a in ("0.01", "0.1") for b in ("0.0", "0.5")}
    for row in rows:
        params = {name: float(row[name]) for name in ("alpha_w", "lambda_w")}
        local = core.run_trial("cartpole", "ac", params, SPEC["steps"], int(row["seed"]), SPEC["curve_points"])
        assert row["status"] == "done" and row["error"] == "" and row["attempts"] == "1"
        assert float(row["total_return"]) == local.total_return and int(row["events"]) == local.events


def test_reproduce_against_a_service_with_specs_from_two_folders(service, tmp_path, capsys, monkeypatch):
    """--url sends the sweeps to the service (nothing is kept locally); --specs twice offers the
    ids of both folders, and an id in both (the same spec) once."""
    monkeypatch.setenv("MLSWEEP_API_TOKEN", TOKEN)
    first, second = tmp_path / "first", tmp_path / "second"
    first.mkdir()
    second.mkdir()
    tiny = {**SPEC, "name": "tiny ac", "seeds": 2}
    (first / "tiny-ac.json").write_text(json.dumps(tiny))
    (second / "tiny-ac.json").write_text(json.dumps(tiny, indent=2))  # the same spec, written otherwise
    (second / "tiny-catv.json").write_text(json.dumps({**tiny, "name": "tiny catv", "algorithm": "catv",
                                                        "grid": {"epsilon": [0.0, 0.1]}}))
    out = tmp_path / "report"
    assert main(["reproduce", "tiny-ac", "tiny-catv", "--url", service, "--specs", str(first),
                 "--specs", str(second), "--out", str(out)]) == 0
    text = (out / "README.md").read_text()
    assert "## tiny-ac:" in text and "## tiny-catv:" in text
    assert not (out / "mlsweep.db").exists()
    err = capsys.readouterr().err
    # "tiny-ac: sweep 1, 4 to run, about ..."
    ids = {line.split(": sweep ")[0]: int(line.split(": sweep ")[1].split(",")[0])
           for line in err.splitlines() if ": sweep " in line}
    assert set(ids) == {"tiny-ac", "tiny-catv"}
    assert main(["status", str(ids["tiny-catv"]), "--url", service]) == 0
    assert "'tiny catv': done" in capsys.readouterr().out


def test_migrate_wait_gives_up_on_a_database_that_never_answers(capsys):
    assert main(["migrate", "--db", "postgresql://postgres@127.0.0.1:1/nowhere", "--wait", "2"]) == 1
    assert "did not answer within 2 s" in capsys.readouterr().err
