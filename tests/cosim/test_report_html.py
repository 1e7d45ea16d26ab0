"""``report.html``: self-contained, has its plots, and its headline equals report.json."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser

import pytest

from cosim.cli.main import main
from cosim.report.headline import HEADLINE, lookup

RUN_S = "20"
EXIT_OK, EXIT_FAILED = 0, 1
PLOTS = 6  # map, spacing, tracking, filter raster, speeds, timing
EXTERNAL = re.compile(r"""(?:src|href)\s*=\s*["']?\s*(?:https?:)?//""", re.IGNORECASE)


class _Page(HTMLParser):
    """Collects the images, the headline cells and every src/href of a page."""

    def __init__(self) -> None:
        super().__init__()
        self.images: list[str] = []
        self.cells: dict[str, object] = {}
        self.links: list[str] = []
        self.scripts = 0

    def handle_starttag(self, tag, attrs) -> None:
        a = dict(attrs)
        if tag == "img":
            self.images.append(a.get("src", ""))
        if tag == "script":
            self.scripts += 1
        for name in ("src", "href"):
            if name in a:
                self.links.append(a[name])
        if "data-key" in a:
            self.cells[a["data-key"]] = json.loads(a["data-value"])


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("html") / "four_way"
    assert main(["run", "four_way", "--until", RUN_S, "--out", str(out), "--quiet"]) in (
        EXIT_OK,
        EXIT_FAILED,
    )
    assert main(["report", str(out), "--quiet"]) == EXIT_OK
    page = _Page()
    text = (out / "report.html").read_text(encoding="utf-8")
    page.feed(text)
    return out, text, page, json.loads((out / "report.json").read_text())


def test_page_is_self_contained(run) -> None:
    _, text, page, _ = run
    assert not EXTERNAL.search(text)
    assert all(link.startswith("data:") for link in page.links), page.links[:3]
    assert page.scripts == 0


def test_page_has_every_plot_inline(run) -> None:
    _, text, page, _ = run
    inline = [s for s in page.images if s.startswith("data:image/png;base64,")]
    assert len(inline) == PLOTS
    assert all(len(s) > 1000 for s in inline)  # a real image, not an empty placeholder
    for title in ("Intersection map", "Spacing", "Tracking error", "Safety filter", "Timing"):
        assert f"<h2>{title}</h2>" in text


def test_headline_numbers_equal_report_json(run) -> None:
    _, text, page, report = run
    for key, _label, path, _unit, _fmt in HEADLINE:
        assert key in page.cells, key
        assert page.cells[key] == lookup(report, path), key
    verdict = "PASS" if report["pass"] else "FAIL"
    assert f">{verdict}</span>" in text
    for reason in report["reasons"]:
        assert reason in text or reason.replace(">", "&gt;") in text


def test_the_frozen_heap_changes_no_byte_and_is_undone(run, monkeypatch) -> None:
    """The page's collections skip the heap alive before it (``_heap_frozen``, issue 20:
    the run's tail): each collection after the first full one runs with objects
    frozen, the page is the one drawn without the freeze byte for byte, and nothing
    is left frozen."""
    import gc
    from contextlib import nullcontext

    from cosim.report import html

    out, _, _, report = run
    frozen_at: list[int] = []

    def seen(phase: str, info: dict) -> None:
        if phase == "start" and info["generation"] == 2:
            frozen_at.append(gc.get_freeze_count())

    gc.callbacks.append(seen)
    try:
        page = html.render_html(out, report)
    finally:
        gc.callbacks.remove(seen)
    assert gc.get_freeze_count() == 0
    assert frozen_at[0] == 0 and len(frozen_at) > PLOTS  # the full one, then the figures'
    assert all(n > 0 for n in frozen_at[1:]), frozen_at
    monkeypatch.setattr(html, "_heap_frozen", nullcontext)
    monkeypatch.setattr(html.gc, "freeze", lambda: None)
    assert html.render_html(out, report) == page


def test_an_earlier_freeze_is_left_in_place(run) -> None:
    """A caller that froze the heap before keeps it frozen (the page does not unfreeze
    what it did not freeze)."""
    import gc

    from cosim.report import html

    out, _, _, report = run
    gc.freeze()
    try:
        before = gc.get_freeze_count()
        html.render_html(out, report)
        assert gc.get_freeze_count() >= before > 0
    finally:
        gc.unfreeze()


def test_the_c_librarys_trim_is_looked_up_once(monkeypatch) -> None:
    """``find_library`` forks ``ldconfig``; the page trims 13 times (issue 20: the run's
    tail): one look-up per process."""
    import ctypes.util

    from cosim.report import html

    looked_up: list[str] = []
    find = ctypes.util.find_library

    def counted(name: str) -> str | None:
        looked_up.append(name)
        return find(name)

    monkeypatch.setattr(ctypes.util, "find_library", counted)
    html._malloc_trim.cache_clear()
    for _ in range(3):
        html.release_memory()
    assert looked_up == ["c"]
