"""Screenshots of every page of the dashboard on real results (the committed mountain car
sweeps), for the README: ``MLSWEEP_SCREENSHOTS=docs/screenshots ./dev test tests/dashboard``
writes them there; otherwise they go to the test's temporary folder, and the pages are still
checked to draw without an error."""

import os
import shutil
import sqlite3
from pathlib import Path

from playwright.sync_api import expect

from tests.support import free_port, kill_group, start_service

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "docs" / "results" / "mountaincar" / "mlsweep.db"


def newest_sweep(db: Path, sweep: str) -> int:
    """The id of the newest sweep of that spec id in the database (ids move when it is computed again)."""
    with sqlite3.connect(db) as con:
        (found,) = con.execute("SELECT max(id) FROM sweep WHERE name LIKE ?", (f"{sweep}:%",)).fetchone()
    assert found is not None, f"no {sweep} sweep in {db}"
    return found


def test_screenshots_of_every_page(tmp_path, watched):
    db = tmp_path / "mountaincar.db"
    shutil.copy(RESULTS, db)
    clipped, truncated = newest_sweep(db, "mc-low-step-clipped"), newest_sweep(db, "mc-low-step-truncated")
    out = Path(os.environ.get("MLSWEEP_SCREENSHOTS") or tmp_path / "screenshots")
    out.mkdir(parents=True, exist_ok=True)
    proc, url = start_service(f"sqlite:///{db}", free_port(), extra=["--no-dispatcher"])
    page = watched.page
    try:
        page.goto(url + "/")
        expect(page.locator("#sweeps tbody tr").first).to_be_visible()
        page.screenshot(path=out / "sweeps.png", full_page=True)
        page.goto(f"{url}/#/sweeps/{clipped}")
        expect(page.locator("#results-table tbody tr.best")).to_have_count(1)
        page.wait_for_function("() => ['sensitivity', 'curves', 'significance']"
                               ".every(id => (document.getElementById(id).data || []).length)")
        page.screenshot(path=out / "sweep.png", full_page=True)
        page.goto(f"{url}/#/compare?a={clipped}&b={truncated}")
        expect(page.locator("#best-vs-best tbody tr")).to_have_count(1)
        page.screenshot(path=out / "compare.png", full_page=True)
        page.goto(f"{url}/#/submit")
        page.locator("#template").click()
        expect(page.locator("#parameters table")).to_contain_text("alpha_w")
        page.screenshot(path=out / "submit.png", full_page=True)
        watched.assert_clean()
    finally:
        kill_group(proc)
    assert sorted(p.name for p in out.glob("*.png")) >= ["compare.png", "submit.png", "sweep.png", "sweeps.png"]
