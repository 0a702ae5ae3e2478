"""This machine's speed against the cost priors (``core.costs.machine_scale``: 1 where its kind of
CPU has priors of its own, else a probe), found in a child process: the service's own process
neither compiles the probe's trial nor waits for it, and its estimates use the figure once it is there.

For a service whose dispatcher runs its trials on this machine (`mlsweep serve` on an embedded
Ray); a cluster's machines are not this one, and there the database's trials scale the priors.
"""

import contextlib
import subprocess
import sys
import threading

from worker.child import die_with_parent

PROBE = "from core.costs import machine_scale; print(machine_scale())"


class MachineProbe:
    def __init__(self) -> None:
        self.proc = subprocess.Popen([sys.executable, "-c", PROBE], stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True, preexec_fn=die_with_parent)
        self._scale: float | None = None
        self._read = False
        self._lock = threading.Lock()  # requests ask from several threads

    def scale(self) -> float | None:
        """The probe's scale once the child has measured it; None before (or if it failed)."""
        with self._lock:
            if not self._read and self.proc.poll() is not None:
                self._read = True
                assert self.proc.stdout is not None
                with contextlib.suppress(ValueError):  # nothing printed: None
                    self._scale = float(self.proc.stdout.read()) if self.proc.returncode == 0 else None
            return self._scale

    def wait(self, timeout: float) -> None:
        """Until the child has measured, or ``timeout`` seconds."""
        try:
            self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            pass

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait()
