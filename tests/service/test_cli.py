"""The command line's own behaviour, apart from the service it talks to."""

import json

import pytest

from service.cli.main import THESIS_SPECS, Progress, _interruptible, main, spec_files, wait_for_sweeps


def counts(done: int, total: int = 4) -> dict[str, int]:
    return {"total": total, "pending": total - done, "running": 0, "done": done, "failed": 0, "cancelled": 0}


def test_progress_in_a_log_is_one_line_per_change_at_most_every_interval(capsys, monkeypatch):
    clock = iter([0.0, 1.0, 2.0, 40.0, 41.0, 42.0])
    monkeypatch.setattr("service.cli.main.time.monotonic", lambda: next(clock))
    progress = Progress(every=30.0)  # capsys' stderr is not a terminal
    for done, finished in [(0, False), (1, False), (1, False), (2, False), (3, False), (4, True)]:
        progress.show(counts(done), finished)
    lines = capsys.readouterr().err.splitlines()
    assert "\r" not in "".join(lines)
    # the first; 1 at t=1 and t=2 held back (under 30 s); 2 at t=40; 3 at t=41 held back; the last
    assert [line.split("]")[1].split("(")[0].strip() for line in lines] == ["0/4", "2/4", "4/4"]


def test_ctrl_c_while_waiting_exits_130_with_the_hint(capsys):
    with pytest.raises(SystemExit) as stop, _interruptible("the same command resumes"):
        raise KeyboardInterrupt
    assert stop.value.code == 130
    assert capsys.readouterr().err.strip() == "mlsweep: interrupted; the same command resumes"


def test_spec_folders_combine_and_an_id_in_two_must_be_the_same_spec(tmp_path, capsys):
    both = spec_files([THESIS_SPECS, THESIS_SPECS.parent / "extra"])
    assert both["mc-epsilon"].parent == THESIS_SPECS
    assert both["mc-epsilon-thesis-greedy"].parent.name == "extra"
    assert both["cp-single"].parent == THESIS_SPECS  # repeated in extra/, unchanged
    changed = json.loads((THESIS_SPECS / "mc-trace.json").read_text()) | {"steps": 10}
    (tmp_path / "mc-trace.json").write_text(json.dumps(changed))
    with pytest.raises(ValueError, match="sweep mc-trace is in .* and in .*, differently"):
        spec_files([THESIS_SPECS, tmp_path])
    assert main(["reproduce", "--specs", str(THESIS_SPECS), "--specs", str(tmp_path), "--out", str(tmp_path)]) == 2
    assert "differently" in capsys.readouterr().err
    assert main(["reproduce", "--specs", str(tmp_path / "nowhere"), "--out", str(tmp_path)]) == 2
    assert "no folder of specs at" in capsys.readouterr().err


def test_status_says_when_pending_trials_are_of_another_results_version(capsys, monkeypatch):
    sweep = {"id": 3, "name": "x", "status": "running",
             "progress": counts(1) | {"pending_other_version": 3}}
    monkeypatch.setattr("service.cli.main.Client.sweep", lambda self, sweep_id: sweep)
    assert main(["status", "3"]) == 0
    out = capsys.readouterr().out
    assert "1/4 (running 0, failed 0, 3 of another results version)" in out
    assert "3 pending trials are of another version" in out and "submit the spec again" in out
    sweep["progress"]["pending_other_version"] = 0
    assert main(["status", "3"]) == 0
    assert "another" not in capsys.readouterr().out


def test_every_error_is_one_line_and_its_exit_code(tmp_path, capsys):
    """2 for bad input (a file, a spec, anything the service refuses as 4xx), 1 for a failure."""
    assert main(["submit", str(tmp_path / "missing.json")]) == 2
    assert "cannot read" in capsys.readouterr().err
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    assert main(["submit", str(tmp_path / "list.yaml")]) == 2
    assert "a spec is a mapping" in capsys.readouterr().err
    (tmp_path / "broken.yaml").write_text("name: [unclosed\n")
    assert main(["submit", str(tmp_path / "broken.yaml")]) == 2
    assert "neither JSON nor YAML" in capsys.readouterr().err
    (tmp_path / "ok.json").write_text(json.dumps({"name": "x"}))
    assert main(["submit", str(tmp_path / "ok.json"), "--url", "http://127.0.0.1:9"]) == 1  # nobody there
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "did not answer" in err and "Traceback" not in err
    assert main(["status", "1", "--url", "http://127.0.0.1:9"]) == 1


def test_waiting_shows_the_time_left_asked_again_every_interval(capsys, monkeypatch):
    """The progress line carries the work not done over this machine's CPUs, as the service
    estimates it from the trials that finished: asked once every interval, not every poll."""
    clock = [0.0]
    monkeypatch.setattr("service.cli.main.time.monotonic", lambda: clock[0])
    monkeypatch.setattr("service.cli.main.time.sleep", lambda s: clock.__setitem__(0, clock[0] + 20.0))
    monkeypatch.setattr("service.cli.main.os.cpu_count", lambda: 2)
    done = iter([0, 1, 2, 3, 4])
    asked = []

    class Service:
        def sweep(self, sweep_id):  # noqa: ANN001, ANN202 - the client's
            n = next(done)
            return {"status": "done" if n == 4 else "running", "progress": counts(n)}

        def work(self, sweep_ids):  # noqa: ANN001, ANN202 - the client's
            asked.append(clock[0])
            return {"sweeps": sweep_ids, "to_run": 4 - len(asked), "estimated_seconds": 240.0 / len(asked)}

    wait_for_sweeps(Service(), [1], refresh=30.0)
    lines = capsys.readouterr().err.splitlines()
    assert asked == [0.0, 40.0]  # at the start, then at the first poll 30 s on
    assert lines[0].endswith("(running 0, failed 0, ~2.0 min left on 2 CPUs)")
    assert lines[-1].endswith("4/4 (running 0, failed 0)")  # when it ends, nothing left to say
    assert any(line.endswith("~1.0 min left on 2 CPUs)") for line in lines)


def test_waiting_asks_no_more_of_a_sweep_that_ended(capsys, monkeypatch):
    """A sweep that ended no longer changes: the poll asks only for the others (a reproduction's
    fourteen sweeps, asked every second, were 2 % of a CPU), and the progress still sums them all."""
    monkeypatch.setattr("service.cli.main.time.sleep", lambda s: None)
    polls = {1: iter([2, 4]), 2: iter([0, 1, 2, 3, 4])}
    asked = []

    class Service:
        def sweep(self, sweep_id):  # noqa: ANN001, ANN202 - the client's
            asked.append(sweep_id)
            n = next(polls[sweep_id])
            return {"status": "done" if n == 4 else "running", "progress": counts(n)}

        def work(self, sweep_ids):  # noqa: ANN001, ANN202 - the client's
            return {"sweeps": sweep_ids, "to_run": 0, "estimated_seconds": 0.0}

    sweeps = wait_for_sweeps(Service(), [1, 2])
    assert asked == [1, 2, 1, 2, 2, 2, 2]
    assert [s["status"] for s in sweeps] == ["done", "done"]
    assert capsys.readouterr().err.splitlines()[-1].endswith("8/8 (running 0, failed 0)")


def test_serve_freezes_its_start_up_out_of_the_garbage_collector(tmp_path, monkeypatch):
    """`mlsweep serve` leaves the objects of its start out of every later collection, whose full
    walks of them held every request up otherwise (``service.heap.settle_heap``)."""
    import gc

    from fastapi.testclient import TestClient

    from service.store.migrate import upgrade

    served = []
    monkeypatch.setattr("uvicorn.run", lambda app, **_: served.append(app))
    db = f"sqlite:///{tmp_path / 'serve.db'}"
    upgrade(db)
    assert main(["serve", "--db", db, "--no-dispatcher"]) == 0
    gc.unfreeze()
    with TestClient(served[0]) as client:  # the app starts: its lifespan's start runs
        assert client.get("/health").status_code == 200
        assert gc.get_freeze_count() > 10_000
