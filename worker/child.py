"""The dispatcher of `mlsweep serve` as a child process (`mlsweep worker --sole-dispatcher`).

Apart from the API's process, the dispatcher and the Ray driver it embeds never compete with
requests for one interpreter lock, and the API's load never delays the recording of results.
The child is restarted if it dies while the service runs, ends when the service stops
(SIGTERM, then it shuts its Ray down), and gets SIGTERM from the kernel if the service's
process is killed outright, so nothing of it outlives the service.
"""

import ctypes
import logging
import os
import signal
import subprocess
import sys
import threading

log = logging.getLogger("mlsweep.dispatcher")
PR_SET_PDEATHSIG = 1
RESTART_SECONDS = 2.0
STOP_SECONDS = 30.0


def die_with_parent() -> None:  # runs in the child between fork and exec (Linux)
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


class DispatcherProcess:
    def __init__(self, env: dict[str, str], ray_address: str | None = None) -> None:
        """``env``: the settings the child reads (MLSWEEP_DB, MLSWEEP_LEASE_SECONDS, ...)."""
        self.command = [sys.executable, "-m", "service.cli", "worker", "--sole-dispatcher",
                        *(["--ray-address", ray_address] if ray_address else [])]
        self.env = {**os.environ, **env}
        self.proc: subprocess.Popen[bytes] | None = None
        self._stopping = threading.Event()
        self._watcher = threading.Thread(target=self._watch, name="dispatcher-process", daemon=True)

    def _spawn(self) -> None:
        # a process group of its own, with the Ray processes it starts: when it ends, whatever
        # of them is left (a stop that came while Ray was starting) goes with the group
        self.proc = subprocess.Popen(self.command, env=self.env, preexec_fn=die_with_parent,
                                     start_new_session=True)

    def _sweep_group(self) -> None:
        assert self.proc is not None
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    def start(self) -> None:
        self._spawn()
        self._watcher.start()

    def _watch(self) -> None:
        while not self._stopping.is_set():
            assert self.proc is not None
            code = self.proc.wait()
            if self._stopping.is_set():
                return
            self._sweep_group()
            log.error("the dispatcher process ended (exit %s); starting another in %g s", code, RESTART_SECONDS)
            if not self._stopping.wait(RESTART_SECONDS):
                self._spawn()

    def stop(self) -> None:
        """SIGTERM, and the time to shut Ray down; then SIGKILL to what is left of its group."""
        self._stopping.set()
        if self.proc is None:
            return
        self.proc.send_signal(signal.SIGTERM)
        try:
            self.proc.wait(timeout=STOP_SECONDS)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self._sweep_group()
