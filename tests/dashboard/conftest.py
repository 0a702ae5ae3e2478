"""A real headless Chromium (Debian's, driven by Playwright) and pages that record every
console error, page error, failed request and error answer, so a test can say there were none."""

import os
import shutil
from collections.abc import Iterator
from dataclasses import dataclass, field

import pytest
from playwright.sync_api import Browser, Page, sync_playwright

CHROMIUM = os.environ.get("MLSWEEP_CHROMIUM", "/usr/bin/chromium")


# the package's, not the session's: Playwright's sync API keeps an event loop running in this
# thread while it is open, and a later test's asyncio.run() would find it there
@pytest.fixture(scope="package")
def browser() -> Iterator[Browser]:
    if not shutil.which(CHROMIUM):
        pytest.fail(f"no Chromium at {CHROMIUM}: ./dev test installs Debian's chromium package")
    with sync_playwright() as p:
        # root in a container has no user namespace for Chromium's sandbox
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox"])
        yield b
        b.close()


@dataclass
class Watched:
    """A page and what went wrong on it."""

    page: Page
    problems: list[str] = field(default_factory=list)
    dialogs: list[str] = field(default_factory=list)
    allowed_statuses: set[int] = field(default_factory=set)

    def assert_clean(self) -> None:
        assert self.problems == [], self.problems
        assert self.dialogs == [], f"the page opened dialogs: {self.dialogs}"


@pytest.fixture
def watched(browser: Browser) -> Iterator[Watched]:
    context = browser.new_context(viewport={"width": 1300, "height": 900})
    page = context.new_page()
    w = Watched(page)
    page.on("console", lambda m: m.type == "error" and w.problems.append(f"console: {m.text}"))
    page.on("pageerror", lambda e: w.problems.append(f"page error: {e}"))
    page.on("requestfailed", lambda r: w.problems.append(f"request failed: {r.method} {r.url} {r.failure}"))
    page.on("response", lambda r: r.status >= 400 and r.status not in w.allowed_statuses
            and w.problems.append(f"{r.status} from {r.request.method} {r.url}"))

    def on_dialog(d) -> None:  # noqa: ANN001 - playwright's Dialog
        w.dialogs.append(f"{d.type}: {d.message}")
        d.dismiss()

    page.on("dialog", on_dialog)
    yield w
    context.close()
