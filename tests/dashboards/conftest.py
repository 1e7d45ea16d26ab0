"""Shared fixtures: one short recorded four_way run for the replay and page tests."""

from __future__ import annotations

import pytest

from cosim.cli.main import main

RECORDED_S = "30"  # simulated seconds of the recorded run (vehicles enter from t ~ 4 s)


@pytest.fixture(scope="session")
def recorded_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("dash") / "four_way"
    code = main(["run", "four_way", "--until", RECORDED_S, "--out", str(out), "--quiet"])
    assert code in (0, 1), f"cosim run exited {code}"
    return out


CHROMIUM = "/usr/bin/chromium"  # Debian's package; `make test` installs it when missing
CHROMIUM_ARGS = [  # root in a sandbox, no GPU, and no calls home (the network is closed)
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


@pytest.fixture(scope="session")
def browser():
    from pathlib import Path

    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).is_file():
        pytest.fail(
            f"{CHROMIUM} not found: the browser tests need Debian's chromium "
            "(`make test` installs it with apt; or `apt-get install chromium`)"
        )
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


class PageLog:
    """What went wrong on a page: console errors, uncaught exceptions, requests that
    failed and responses with an HTTP error status; with :meth:`all`, also the errors the
    page kept itself (``window.cosimDashboard.errors``: failed fetches, rejections)."""

    def __init__(self, page) -> None:
        self.page = page
        self.errors: list[str] = []
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(f"uncaught: {e}"))
        page.on(
            "requestfailed",
            lambda r: self.errors.append(f"failed: {r.method} {r.url}: {r.failure}"),
        )
        page.on(
            "response",
            lambda r: r.status >= 400 and self.errors.append(f"HTTP {r.status}: {r.url}"),
        )

    def all(self) -> list[str]:
        kept = self.page.evaluate("window.cosimDashboard ? window.cosimDashboard.errors : []")
        return [*self.errors, *(f"page: {e}" for e in kept)]
