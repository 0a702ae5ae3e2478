"""What several tests need: a free port, a real `mlsweep serve` in a process group of its
own, and waits that end at a deadline with a message (none polls forever)."""

import os
import select
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import httpx

from service.cli.main import embedded_service

TABLES = "sweep_trial, sweep_config, trial, sweep, config"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_until(what: str, check: Callable[[], Any], timeout: float = 240.0, every: float = 0.2) -> Any:
    """``check()``'s first true value, or an AssertionError saying ``what`` did not happen."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = check()
        if value:
            return value
        time.sleep(every)
    raise AssertionError(f"{what}: not within {timeout:g} s")


def wait_done(get: Callable[[str], httpx.Response], sweep_id: int, timeout: float = 240) -> dict:
    """The sweep once it has ended (done, failed or cancelled)."""
    def ended() -> dict | None:
        s = get(f"/sweeps/{sweep_id}").json()
        return s if s.get("status") in ("done", "failed", "cancelled") else None

    return wait_until(f"sweep {sweep_id} ends", ended, timeout, every=0.3)


def serve_in_process(db_url: str):  # noqa: ANN201 - a TestClient to use as a context
    return embedded_service(db_url, lease_seconds=30)


def start_service(db_url: str, port: int, extra: tuple[str, ...] | list[str] = (),
                  stderr: Any = subprocess.DEVNULL, env: dict[str, str] | None = None) -> tuple[subprocess.Popen, str]:
    env = {**os.environ, "MLSWEEP_DB": db_url, "MLSWEEP_LEASE_SECONDS": "20", **(env or {})}
    proc = subprocess.Popen([sys.executable, "-m", "service.cli", "serve", "--port", str(port), *extra], env=env,
                            start_new_session=True, stdout=subprocess.DEVNULL, stderr=stderr, text=True)
    url = f"http://127.0.0.1:{port}"

    def answers() -> bool:
        try:
            return httpx.get(url + "/health", timeout=1).status_code == 200
        except httpx.HTTPError:
            return False

    try:
        wait_until("the service answers", answers, timeout=120, every=0.5)
    except AssertionError:
        proc.kill()
        raise
    return proc, url


def kill_group(proc: subprocess.Popen) -> None:
    """SIGKILL to the service's process group, as in a crash (its dispatcher's process,
    in a group of its own, is told by the kernel and stops its Ray)."""
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


def wait_for_line(proc: subprocess.Popen, text: str, timeout: float = 120) -> None:
    """Until ``proc`` writes a line with ``text`` on stderr."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ready, _, _ = select.select([proc.stderr], [], [], 1.0)
        if ready:
            line = proc.stderr.readline()
            if text in line:
                return
            if not line and proc.poll() is not None:
                break
    raise AssertionError(f"the process did not say {text!r}")
