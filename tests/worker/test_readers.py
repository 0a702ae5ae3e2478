"""100 readers at once while a sweep runs, against a real `mlsweep serve`: every request is
answered, and every result of the sweep is recorded (times are benchmarks', not tests')."""

import asyncio
import time

import httpx
import pytest

from tests.support import free_port, kill_group, start_service, wait_done

pytestmark = pytest.mark.ray
SPEC = {"name": "read while running", "env": "mountaincar", "algorithm": "catv", "steps": 300_000, "seeds": 10,
        "grid": {"epsilon": [0.0, 0.1]}, "curve_points": 10}
READERS = 100
ROUNDS = 5


async def reader(url: str, k: int, paths: list[str]) -> list[int]:
    async with httpx.AsyncClient(base_url=url, timeout=120) as http:
        return [(await http.get(paths[(k + i) % len(paths)])).status_code for i in range(ROUNDS)]


async def readers(url: str, paths: list[str]) -> list[int]:
    answers = await asyncio.gather(*(reader(url, k, paths) for k in range(READERS)))
    return [status for a in answers for status in a]


def wait_until_running(url: str, sid: int, timeout: float = 240) -> dict:
    """The sweep once its first trial is done."""
    deadline = time.monotonic() + timeout
    while (sweep := httpx.get(f"{url}/sweeps/{sid}").json())["progress"]["done"] < 1:
        assert time.monotonic() < deadline, "no trial finished"
        time.sleep(0.2)
    return sweep


def test_a_hundred_readers_during_a_sweep_are_all_answered(tmp_path):
    proc, url = start_service(f"sqlite:///{tmp_path / 'readers.db'}", free_port())
    try:
        sid = httpx.post(url + "/sweeps", json=SPEC).json()["id"]
        paths = [f"/sweeps/{sid}", f"/sweeps/{sid}/results", f"/sweeps/{sid}/trials?limit=5",
                 f"/sweeps/{sid}/significance", f"/sweeps/{sid}/curves", "/sweeps", "/health"]
        before = wait_until_running(url, sid)
        statuses = asyncio.run(readers(url, paths))
        final = wait_done(lambda p: httpx.get(url + p), sid)
        trials = httpx.get(f"{url}/sweeps/{sid}/trials").json()["trials"]
    finally:
        kill_group(proc)
    assert len(statuses) == READERS * ROUNDS and set(statuses) == {200}
    assert before["status"] == "running" and before["progress"]["done"] < 20  # they read while it ran
    assert final["status"] == "done" and final["progress"]["done"] == 20
    assert len(trials) == 20 and all(t["status"] == "done" and t["attempts"] == 1 for t in trials)
