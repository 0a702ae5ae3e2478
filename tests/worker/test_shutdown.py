"""`mlsweep serve` and `mlsweep worker`, stopped by SIGTERM (systemd, `docker stop`) or by
Ctrl-C (SIGINT to the terminal's process group), leave no process of theirs running: not
in their session or process group, and no new Ray process anywhere."""

import os
import signal
import subprocess
import sys
import time

import pytest

from tests.support import free_port, start_service, wait_for_line

pytestmark = [pytest.mark.ray, pytest.mark.alone]  # any new Ray process would be counted
RAY_NAMES = ("ray::", "raylet", "gcs_server", "dashboard", "runtime_env")


def processes() -> list[tuple[int, int, int, str]]:
    """(pid, session, process group, command line) of every process."""
    out = subprocess.run(["ps", "-eo", "pid=,sid=,pgid=,args="], capture_output=True, text=True, check=True)
    rows = []
    for line in out.stdout.splitlines():
        pid, sid, pgid, args = line.split(None, 3)
        rows.append((int(pid), int(sid), int(pgid), args))
    return rows


def ray_processes() -> set[int]:
    # Ray's of this test session (the local_ray fixture's) may come and go; they are not the service's
    ours = os.getsid(0)
    return {pid for pid, sid, _, args in processes() if sid != ours and any(n in args for n in RAY_NAMES)}


def left_behind(proc: subprocess.Popen, ray_before: set[int], timeout: float = 30) -> list[str]:
    """What is still running of ``proc``'s session and group, and Ray processes that are new."""
    deadline = time.monotonic() + timeout
    while True:
        left = [args for pid, sid, pgid, args in processes() if proc.pid in (sid, pgid)]
        left += [f"ray {pid}" for pid in ray_processes() - ray_before]
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.5)


def stop(proc: subprocess.Popen, how: str) -> int:
    if how == "SIGTERM":
        proc.send_signal(signal.SIGTERM)
    else:  # Ctrl-C: the terminal signals the whole foreground process group
        os.killpg(proc.pid, signal.SIGINT)
    return proc.wait(timeout=60)


def kill_rest(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


@pytest.mark.parametrize("how", ["SIGTERM", "ctrl-c"])
def test_serve_leaves_nothing_behind(tmp_path, how):
    ray_before = ray_processes()
    proc, _ = start_service(f"sqlite:///{tmp_path / 'stop.db'}", free_port())
    try:
        deadline = time.monotonic() + 180  # the dispatcher's process starts its Ray after the API
        while not ray_processes() - ray_before:
            assert time.monotonic() < deadline, "the service's embedded Ray did not start"
            time.sleep(0.5)
        assert stop(proc, how) in (0, -signal.SIGTERM, -signal.SIGINT)
        assert left_behind(proc, ray_before) == []
    finally:
        kill_rest(proc)


@pytest.mark.postgres
@pytest.mark.parametrize("how", ["SIGTERM", "ctrl-c"])
def test_worker_leaves_nothing_behind(pg_database, how):
    ray_before = ray_processes()
    env = {**os.environ, "MLSWEEP_DB": pg_database}
    proc = subprocess.Popen([sys.executable, "-m", "service.cli", "worker"], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        wait_for_line(proc, "dispatching")
        assert stop(proc, how) == 0
        assert "stopped" in proc.stderr.read()
        assert left_behind(proc, ray_before) == []
    finally:
        kill_rest(proc)
