"""Whether two run folders' reports are the same: ``report.json`` and ``report.html``.

    python bench/report_identical.py RUN_A RUN_B

Built from copies of one record by two trees (before/after a change of the report
builder), the folders differ only in their path: ``run_dir`` in the JSON and the
folder's path in the page are replaced by a placeholder before comparing; everything
else must be equal byte for byte (the JSON as written, floats and key order included).
Exit 0 when both files are identical, 1 otherwise (the first differing key or offset
is printed).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

PLACEHOLDER = "<RUN_DIR>"


def _flat(value: object, key: str = "") -> dict[str, object]:
    if isinstance(value, dict):
        out: dict[str, object] = {}
        for k, v in value.items():
            out.update(_flat(v, f"{key}.{k}" if key else str(k)))
        return out
    return {key: value}


def same_json(a: Path, b: Path) -> list[str]:
    """Keys whose values differ (``run_dir`` aside); empty when the files agree."""
    texts = []
    for folder in (a, b):
        text = (folder / "report.json").read_text(encoding="utf-8")
        texts.append(text.replace(json.dumps(str(folder))[1:-1], PLACEHOLDER))
    if texts[0] == texts[1]:
        return []
    fa, fb = (_flat(json.loads(t)) for t in texts)
    keys = [k for k in sorted(fa.keys() | fb.keys()) if fa.get(k) != fb.get(k)]
    out = []
    for k in keys:
        va, vb = fa.get(k), fb.get(k)
        if isinstance(va, float) and isinstance(vb, float) and va and vb:
            out.append(f"{k} ({va!r} vs {vb!r}, relative {abs(va - vb) / abs(va):.1e})")
        else:
            out.append(k)
    return out or ["(same values, different text: key order or float formatting)"]


def same_html(a: Path, b: Path) -> int | None:
    """Offset of the first differing byte of the pages (paths replaced), None if equal."""
    pages = []
    for folder in (a, b):
        raw = (folder / "report.html").read_bytes()
        pages.append(raw.replace(str(folder).encode(), PLACEHOLDER.encode()))
    if pages[0] == pages[1]:
        return None
    n = min(len(pages[0]), len(pages[1]))
    return next((i for i in range(n) if pages[0][i] != pages[1][i]), n)


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    a, b = (Path(p) for p in argv)
    keys = same_json(a, b)
    print("report.json:", "identical" if not keys else f"differs at {', '.join(keys[:20])}")
    html = None
    if (a / "report.html").is_file() and (b / "report.html").is_file():
        html = same_html(a, b)
        print("report.html:", "identical" if html is None else f"differs at byte {html}")
    else:
        print("report.html: not in both folders")
    return 0 if not keys and html is None else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
