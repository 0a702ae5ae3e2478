"""How soon the dashboard's sweep page of a 100,000-trial sweep is usable, in a real browser.

    .venv/bin/python bench/bench_dashboard.py [--rounds 5]

Builds a SQLite database with one sweep of 1,000 configurations x 100 seeds, every trial
done (returns and 100-point curves made up: the timing does not depend on them), serves it
with ``mlsweep serve --no-dispatcher`` and opens ``/#/sweeps/1`` in headless Chromium
(Debian's, as the tests).  Two moments: "usable", when the first screen shows the sweep's
progress and its results table (the best configuration marked), and "drawn", when the
sensitivity plot, the learning curves and the significance matrix are drawn below it too.  The first
load computes the aggregates (the server caches them until a trial of the sweep changes);
the later ones are reloads.  Run by hand, not in CI.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import numpy as np
from playwright.sync_api import sync_playwright
from sqlalchemy import update

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_db import SPEC  # noqa: E402
from service.store import queue  # noqa: E402
from service.store.engine import make_engine, make_sessionmaker, session_scope  # noqa: E402
from service.store.migrate import upgrade  # noqa: E402
from service.store.models import Trial, TrialStatus  # noqa: E402
from service.store.specs import expand  # noqa: E402
from tests.support import free_port, wait_until  # noqa: E402

USABLE = "() => document.querySelector('#sweep-name') && document.querySelector('#results-table tbody tr.best')"
DRAWN = "() => ['sensitivity', 'curves', 'significance'].every(id => (document.getElementById(id).data || []).length)"


def build(url: str) -> None:
    upgrade(url)
    sessions = make_sessionmaker(make_engine(url))
    configs, seeds = expand(SPEC, max_trials=200_000)
    curve = (-np.linspace(1.0, 0.5, SPEC.curve_points)).astype("<f8").tobytes()
    with session_scope(sessions) as session:
        queue.enqueue_sweep(session=session, name=SPEC.name, spec=SPEC.model_dump(mode="json"),
                            configs=configs, seeds=seeds)
    with session_scope(sessions) as session:
        session.execute(update(Trial).values(status=TrialStatus.done, total_return=-(Trial.id % 97) - Trial.seed,
                                             events=Trial.id % 97, seconds=1.0, curve=curve))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        db = f"sqlite:///{tmp}/dashboard.db"
        start = time.perf_counter()
        build(db)
        print(f"built a sweep of {len(expand(SPEC, max_trials=200_000)[0]):,} configurations x {SPEC.seeds} seeds"
              f" in {time.perf_counter() - start:.1f} s")
        port = free_port()
        url = f"http://127.0.0.1:{port}"
        command = [sys.executable, "-m", "service.cli", "serve", "--port", str(port), "--no-dispatcher"]
        server = subprocess.Popen(command, env={**os.environ, "MLSWEEP_DB": db}, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        try:
            wait_until("the service answers", lambda: _answers(url), timeout=60)
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=os.environ.get("MLSWEEP_CHROMIUM", "/usr/bin/chromium"),
                                            args=["--no-sandbox"])
                page = browser.new_page(viewport={"width": 1300, "height": 900})
                usable, drawn = [], []
                for i in range(args.rounds + 1):
                    start = time.perf_counter()
                    page.goto(f"{url}/#/sweeps/1") if i == 0 else page.reload()
                    page.wait_for_function(USABLE, timeout=120_000, polling=10)
                    usable.append(time.perf_counter() - start)
                    page.wait_for_function(DRAWN, timeout=120_000, polling=10)
                    drawn.append(time.perf_counter() - start)
                browser.close()
        finally:
            server.terminate()
            server.wait()
    print(f"machine: {os.cpu_count()} CPUs, {os.uname().machine}, Python {sys.version.split()[0]}")
    print(f"first load (the server computes the aggregates): usable {usable[0]:6.2f} s, drawn {drawn[0]:6.2f} s")
    print(f"reload, median of {args.rounds}:                          usable {statistics.median(usable[1:]):6.2f} s,"
          f" drawn {statistics.median(drawn[1:]):6.2f} s   (goal: usable <= 1 s)")


def _answers(url: str) -> bool:
    try:
        return httpx.get(url + "/health", timeout=1).status_code == 200
    except httpx.HTTPError:
        return False


if __name__ == "__main__":
    main()
