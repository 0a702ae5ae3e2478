"""Tests marked ``alone`` run with no other test beside them when the suite runs in parallel
(``./dev test`` runs it in pytest-xdist's processes): they stop the PostgreSQL server the others
use, or look for new Ray processes anywhere on the machine.

Every test holds a shared lock on a file of this run for as long as it runs; a test that must
run alone takes it exclusively.  A second file is the gate, taken briefly by every test before
its lock: the test that waits to run alone holds the gate, so no new test starts beside it and
the running ones finish first (without it the shared locks of the other processes could keep it
waiting to the end of the run).
"""

import fcntl
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def turn(alone: bool) -> Iterator[None]:
    """The test's turn: beside others, or alone."""
    run = os.environ.get("PYTEST_XDIST_TESTRUNUID")  # set in every worker process of one run
    if not run:  # a run in one process: every test is alone already
        yield
        return
    base = os.path.join(tempfile.gettempdir(), f"mlsweep-tests-{run}")
    # unlocked explicitly, not by closing: a child forked during the test shares the open files,
    # and would hold the locks for as long as it lives
    with open(base + ".gate", "a") as gate, open(base + ".lock", "a") as lock:
        fcntl.flock(gate, fcntl.LOCK_EX)
        try:
            fcntl.flock(lock, fcntl.LOCK_EX if alone else fcntl.LOCK_SH)
        finally:
            if not alone:
                fcntl.flock(gate, fcntl.LOCK_UN)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
            if alone:
                fcntl.flock(gate, fcntl.LOCK_UN)
