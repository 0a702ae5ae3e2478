"""The command line against a real `mlsweep serve`: submit from JSON, YAML and stdin (with
--wait, and its exit codes), status, results --alpha, the token sent from the environment,
and migrate --wait giving up on a database that never answers."""

import io
import json

import pytest

from service.cli import main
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


def test_migrate_wait_gives_up_on_a_database_that_never_answers(capsys):
    assert main(["migrate", "--db", "postgresql://postgres@127.0.0.1:1/nowhere", "--wait", "2"]) == 1
    assert "did not answer within 2 s" in capsys.readouterr().err
