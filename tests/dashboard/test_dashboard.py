"""The dashboard in a real browser against a real `mlsweep serve` (fresh database, real
sweeps run by its Ray workers): the sweeps page moves by itself while a sweep runs, the
sweep page shows what the API serves and draws its plots, cancel asks for the token and
stops a sweep, and nothing of a spec or an error runs as markup."""

import json
import math
import re
from pathlib import Path

import httpx
import pytest
from playwright.sync_api import expect

from service.store import queue
from service.store.engine import Store
from service.store.models import Trial
from tests.support import free_port, kill_group, start_service, wait_done, wait_until

pytestmark = pytest.mark.ray
TOKEN = "dash-token-7c2f"
AUTH = {"Authorization": f"Bearer {TOKEN}"}
# 4 configurations x 6 seeds of cart pole: long enough to be watched, short enough for CI
SPEC = {"name": "dashboard sweep", "env": "cartpole", "algorithm": "ac", "steps": 40_000, "seeds": 6,
        "grid": {"alpha_w": [0.01, 0.1], "alpha_theta": [0.001, 0.01]}, "curve_points": 20}
XSS = "<img src=x onerror=alert(1)>"


@pytest.fixture(scope="module")
def service(tmp_path_factory):
    db = f"sqlite:///{tmp_path_factory.mktemp('dash') / 'dash.db'}"
    proc, url = start_service(db, free_port(), env={"MLSWEEP_API_TOKEN": TOKEN})
    yield url, db
    kill_group(proc)


def submit(url: str, spec: dict) -> int:
    r = httpx.post(f"{url}/sweeps", json=spec, headers=AUTH, timeout=30)
    assert r.status_code == 201, r.text
    return int(r.json()["id"])


def done_count(page, sweep_id: int) -> int:
    text = page.locator(f"tr[data-sweep='{sweep_id}'] .done-count").inner_text()
    return int(text.split("/")[0])


def test_a_running_sweep_moves_on_the_sweeps_page_and_its_page_shows_the_api_numbers(service, watched):
    url, _ = service
    sweep_id = submit(url, SPEC)
    page = watched.page
    page.goto(url + "/")
    row = page.locator(f"tr[data-sweep='{sweep_id}']")
    expect(row).to_contain_text("dashboard sweep")
    first = done_count(page, sweep_id)
    assert first < 24
    # the page refreshes itself: no reload, no navigation
    wait_until("the sweeps page shows progress", lambda: done_count(page, sweep_id) > first, timeout=120)
    expect(row.locator(".status")).to_have_text(re.compile("running|pending|done"))

    row.locator("a").click()
    expect(page.locator("#sweep-name")).to_have_text("dashboard sweep")
    wait_done(lambda p: httpx.get(url + p, timeout=30), sweep_id)
    expect(page.locator("#sweep-status")).to_have_text("done", timeout=30_000)
    expect(page.locator("#results-table tbody tr td.mean").first).not_to_have_text("–")
    results = httpx.get(f"{url}/sweeps/{sweep_id}/results", timeout=30).json()["configs"]
    wait_until("the table has every configuration's 6 trials",
               lambda: page.locator("#results-table tbody tr").count() == 4
               and all(c == "6" for c in page.locator("#results-table tbody tr td:nth-child(5)").all_inner_texts()),
               timeout=30)
    shown = {}
    for tr in page.locator("#results-table tbody tr").all():
        mean = tr.locator("td.mean")
        shown[int(tr.get_attribute("data-config"))] = (float(mean.get_attribute("data-mean")),
                                                       float(mean.get_attribute("data-se")))
    assert shown == {c["config_id"]: (c["mean"], c["se"]) for c in results}
    best = max(results, key=lambda c: c["mean"])["config_id"]
    assert page.locator("tr.best").get_attribute("data-config") == str(best)
    # the text shown is the same mean, to its 4 significant digits
    text = page.locator("#results-table tbody tr.best td.mean").inner_text().split(" ± ")[0]
    assert math.isclose(float(text.replace(",", "")), shown[best][0], rel_tol=1e-3, abs_tol=1e-3)

    # the intervals are the API's, of the mean and, chosen, of the IQM
    for estimator in ("mean", "iqm"):
        if estimator == "iqm":
            page.locator("#estimator").select_option("iqm")
        api = {c["config_id"]: c["ci"] for c in httpx.get(
            f"{url}/sweeps/{sweep_id}/results?ci=0.95&estimator={estimator}", timeout=30).json()["configs"]}

        def cis():
            return {int(tr.get_attribute("data-config")): {k: float(tr.locator("td.ci").get_attribute(f"data-{k}"))
                                                           for k in ("estimate", "low", "high")}
                    for tr in page.locator("#results-table tbody tr").all()
                    if tr.locator("td.ci").get_attribute("data-low") not in (None, "")}

        wait_until(f"the {estimator} intervals", lambda: cis() == api, timeout=30)  # noqa: B023 - waited here
        assert all(c["low"] < c["high"] for c in api.values())
    # the sensitivity summary: a row per swept parameter, the API's spread
    sens = httpx.get(f"{url}/sweeps/{sweep_id}/sensitivity?ci=0.95", timeout=30).json()["parameters"]
    expect(page.locator("#sensitivity-table tbody tr")).to_have_count(2)
    for p in sens:
        cell = page.locator(f"#sensitivity-table tr[data-parameter='{p['name']}'] td.spread")
        assert float(cell.get_attribute("data-low")) == p["spread"]["low"]
        assert float(cell.get_attribute("data-high")) == p["spread"]["high"]

    # the plots: one sensitivity line per alpha_theta, a curve per chosen configuration, a 4 x 4 matrix
    wait_until("the plots are drawn", lambda: page.evaluate(
        "() => ['sensitivity', 'curves', 'significance'].every(id => (document.getElementById(id).data || []).length)"),
        timeout=30)
    lines = page.evaluate("() => document.getElementById('sensitivity').data.map(t => [t.meta.value, t.y.length])")
    assert sorted(lines) == [["0.001", 2], ["0.01", 2]]
    means = page.evaluate("() => document.getElementById('curves').data.filter(t => t.meta.role === 'mean')"
                          ".map(t => [t.meta.config, t.y.length])")
    top3 = [c["config_id"] for c in sorted(results, key=lambda c: -c["mean"])[:3]]
    assert means == [[c, 20] for c in top3]
    # ticking a fourth configuration adds its curve
    fourth = next(c["config_id"] for c in results if c["config_id"] not in top3)
    page.locator(f"#results-table tr[data-config='{fourth}'] input[type=checkbox]").check()
    wait_until("the fourth curve", lambda: page.evaluate(
        "() => document.getElementById('curves').data.filter(t => t.meta.role === 'mean').length") == 4, timeout=30)
    matrix = page.evaluate("() => { const t = document.getElementById('significance').data[0];"
                           " return [t.z.length, t.z[0].length, t.z.flat().filter(v => v !== null).length]; }")
    assert matrix == [4, 4, 12]
    # the p-values are the API's, and the Holm view is the API's adjusted ones
    api_rows = httpx.get(f"{url}/sweeps/{sweep_id}/significance?alpha=0.05", timeout=30).json()["rows"]
    drawn = page.evaluate("() => document.getElementById('significance').data[0].z.flat().filter(v => v !== null)")
    assert sorted(drawn) == sorted([r["p_value"] for r in api_rows] * 2)
    page.locator("#holm").check()
    wait_until("the Holm view", lambda: sorted(page.evaluate(
        "() => document.getElementById('significance').data[0].z.flat().filter(v => v !== null)"))
        == sorted([r["p_holm"] for r in api_rows] * 2), timeout=30)
    assert all(math.isfinite(p) for p in drawn)
    # the CSV download is the API's export
    with page.expect_download() as download:
        page.locator("#download-csv").click()
    saved = Path(download.value.path()).read_bytes()
    assert saved == httpx.get(f"{url}/sweeps/{sweep_id}/trials?format=csv", timeout=30).content
    assert len(saved.splitlines()) == 25 and download.value.suggested_filename == f"sweep-{sweep_id}.csv"
    watched.assert_clean()


def test_cancel_asks_for_the_token_and_stops_a_running_sweep(service, watched):
    url, _ = service
    sweep_id = submit(url, {**SPEC, "name": "to cancel", "steps": 400_000, "seeds": 30})
    page = watched.page
    page.goto(f"{url}/#/sweeps/{sweep_id}")
    expect(page.locator("#sweep-name")).to_have_text("to cancel")
    page.locator("#cancel").click()
    page.locator("#cancel").click()  # the second click confirms
    expect(page.locator("#token-dialog")).to_be_visible()
    page.locator("#token-input").fill(TOKEN)
    page.locator("#token-ok").click()
    expect(page.locator("#sweep-status")).to_have_text("cancelled", timeout=30_000)
    assert httpx.get(f"{url}/sweeps/{sweep_id}", timeout=30).json()["status"] == "cancelled"
    watched.assert_clean()


def test_a_spec_name_and_a_trial_error_are_shown_as_text(service, watched):
    url, db = service
    sweep_id = submit(url, {**SPEC, "name": XSS, "steps": 200, "seeds": 1, "grid": {"alpha_w": [0.01, 0.1]}})
    wait_done(lambda p: httpx.get(url + p, timeout=30), sweep_id)
    error = "<script>window.pwned = 1</script><img src=y onerror=alert(2)> & more"
    store = Store.open(db)
    try:
        with store.write() as session:
            trial = session.query(Trial).order_by(Trial.id.desc()).first()
            trial.status = "running"
        with store.write() as session:
            assert queue.record_failure(session=session, trial_id=trial.id, error=error)
    finally:
        store.close()
    page = watched.page
    page.goto(url + "/")
    name = page.locator(f"tr[data-sweep='{sweep_id}'] td.name")
    expect(name).to_have_text(XSS)
    assert name.locator("img").count() == 0
    page.goto(f"{url}/#/sweeps/{sweep_id}")
    expect(page.locator("#sweep-name")).to_have_text(XSS)
    expect(page.locator("#failed-table pre.error")).to_have_text(error)
    assert page.locator("main img, main script").count() == 0
    assert page.evaluate("() => window.pwned === undefined")
    watched.assert_clean()  # no alert() ran: no dialog


def test_compare_and_submit(service, watched):
    url, _ = service
    a = submit(url, {**SPEC, "name": "compare a", "steps": 300, "seeds": 3})
    b = submit(url, {**SPEC, "name": "compare b", "algorithm": "catv", "steps": 300, "seeds": 3})
    for sweep_id in (a, b):
        wait_done(lambda p: httpx.get(url + p, timeout=30), sweep_id)
    page = watched.page
    page.goto(f"{url}/#/compare?a={a}&b={b}")
    expected = httpx.get(f"{url}/compare?sweeps={a},{b}", timeout=30).json()
    expect(page.locator("#best-vs-best tbody tr")).to_have_count(1)
    assert page.locator("#best-vs-best tbody td").nth(1).inner_text() == \
        f"{expected['best']['a']} / {expected['best']['b']}"
    expect(page.locator("#setting-by-setting tbody tr")).to_have_count(4)  # the same 4 settings of the grid
    # the probability of improvement of best against best, and the two best's profiles, as the API's
    shown = page.locator("#best-improvement")
    assert [float(shown.get_attribute(f"data-{k}")) for k in ("probability", "low", "high")] == \
        [expected["best_improvement"][k] for k in ("probability", "low", "high")]
    by_test = "not different" if not expected["best"]["significant"] else (
        "A better" if expected["best"]["mean_a"] > expected["best"]["mean_b"] else "B better")
    assert f"the t-test says {by_test}" in shown.inner_text()
    wait_until("the profiles are drawn", lambda: page.evaluate(
        "() => (document.getElementById('profiles').data || []).length") == 6, timeout=30)
    drawn = page.evaluate("() => document.getElementById('profiles').data.filter(t => t.meta.role === 'profile')"
                          ".map(t => [t.meta.config, t.y])")
    assert drawn == [[p["config_id"], p["fraction"]] for p in expected["profiles"]["profiles"]]
    improvements = page.locator("#setting-by-setting td.improvement").all_inner_texts()
    assert len(improvements) == 4 and all(0 <= float(v) <= 1 for v in improvements)

    # submit: a YAML spec with the token; then a spec the API refuses, its errors item by item
    page.goto(f"{url}/#/submit")
    expect(page.locator("#parameters table")).to_contain_text("alpha_w")
    page.locator("#spec").fill("name: from the dashboard\nenv: cartpole\nalgorithm: ac\nsteps: 200\nseeds: 2\n"
                               "grid:\n  alpha_w: [0.01, 0.1]\n")
    page.locator("#submit").click()
    expect(page.locator("#token-dialog")).to_be_visible()
    page.locator("#token-input").fill(TOKEN)
    page.locator("#token-ok").click()
    expect(page.locator("#created")).to_be_visible()
    created = int(page.locator("#created").get_attribute("href").rsplit("/", 1)[1])
    assert httpx.get(f"{url}/sweeps/{created}", timeout=30).json()["name"] == "from the dashboard"
    watched.allowed_statuses.add(422)
    watched.problems.clear()
    page.locator("#spec").fill(json.dumps({**SPEC, "grid": {"alpha_w": [-1, 0.1]}}))
    page.locator("#submit").click()
    expect(page.locator("#submit-errors")).to_contain_text("422")
    errors = page.locator("#submit-errors li").all_inner_texts()
    assert errors and all("alpha_w" in e for e in errors), errors
    # the refused request is the one error the console shows ("Failed to load resource: ... 422")
    assert all("422" in p for p in watched.problems), watched.problems
    watched.problems.clear()
    watched.assert_clean()


def test_with_tokens_for_reads_it_asks_once_and_sends_the_token_with_every_request(tmp_path, watched):
    proc, url = start_service(f"sqlite:///{tmp_path / 'reads.db'}", free_port(), extra=["--no-dispatcher"],
                              env={"MLSWEEP_API_TOKEN": TOKEN, "MLSWEEP_TOKEN_FOR_READS": "1"})
    try:
        sweep_id = submit(url, {**SPEC, "name": "read with a token"})
        page = watched.page
        sent = []
        page.on("request", lambda r: r.url.startswith(url + "/sweeps") and sent.append(r.headers.get("authorization")))
        page.goto(url + "/")
        expect(page.locator("#token-dialog")).to_be_visible()
        page.locator("#token-input").fill(TOKEN)
        page.locator("#token-ok").click()
        expect(page.locator(f"tr[data-sweep='{sweep_id}']")).to_contain_text("read with a token")
        page.locator(f"tr[data-sweep='{sweep_id}'] a").click()
        expect(page.locator("#sweep-name")).to_have_text("read with a token")
        expect(page.locator("#token-dialog")).not_to_be_visible()  # asked once only
        assert len(sent) >= 3 and set(sent) == {f"Bearer {TOKEN}"}, sent
        watched.assert_clean()
    finally:
        kill_group(proc)
