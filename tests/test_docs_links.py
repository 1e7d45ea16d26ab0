"""Every in-repository link of README.md and docs/*.md points at a file and heading that exist.

The "Targets not met" table of docs/measured.md links each target to the section that holds
its figures; in session 16 ten links across five pages pointed at headings that had been
renamed or never existed (a bold paragraph in place of a heading, a branch name dropped from
a title). Anchors follow GitHub's rule: lower case, punctuation but ``-`` and ``_`` dropped,
spaces to ``-``, a repeated heading gets ``-1``, ``-2``, ...
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"\]\(([^)\s#]*)(?:#([^)\s]+))?\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")


def _anchors(page: Path) -> set[str]:
    seen: dict[str, int] = {}
    anchors: set[str] = set()
    fenced = False
    for line in page.read_text().splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        match = None if fenced else HEADING.match(line)
        if match is None:
            continue
        slug = re.sub(r"[^\w\- ]", "", match.group(2).lower()).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        anchors.add(slug if count == 0 else f"{slug}-{count}")
    return anchors


def _broken_links() -> list[str]:
    anchors = {page: _anchors(page) for page in PAGES}
    broken = []
    for page in PAGES:
        for target, anchor in LINK.findall(page.read_text()):
            if target.startswith(("http://", "https://", "mailto:")):
                continue
            dest = (page.parent / target).resolve() if target else page
            if not dest.exists():
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such file)")
            elif (
                anchor and dest.suffix == ".md" and anchor not in anchors.get(dest, _anchors(dest))
            ):
                broken.append(f"{page.relative_to(ROOT)}: {target}#{anchor} (no such heading)")
    return broken


def test_docs_links_resolve() -> None:
    broken = _broken_links()
    assert not broken, "\n".join(broken)


def test_the_anchor_rule_matches_githubs() -> None:
    page = ROOT / "docs" / "measured.md"
    anchors = _anchors(page)
    assert "targets-not-met" in anchors
    assert "the-heavy-grid-240-s-hand19-2026-12-21" in anchors
    assert "the-capacity-with-the-shipped-settings-headway-10-s-follower_areas--false" in _anchors(
        ROOT / "docs" / "efficiency.md"
    )
