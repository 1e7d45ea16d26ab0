"""An independent footprint geometry for the tests (not a test module): rectangles from
poses, Sutherland-Hodgman clipping, polygon area, boundary distance.

Shares no code with ``cosim/safety/footprint.py`` (which uses separating axes); used by
``test_footprint.py`` (a property against it) and the report recomputations. Imported
by basename (pytest's ``prepend`` import mode puts this folder on ``sys.path``).
"""

from __future__ import annotations

import math

OVERLAP_AREA_M2 = 1.0e-9  # intersection area above this: the footprints overlap


def rectangle(x: float, y: float, psi: float, length: float, width: float) -> list:
    """Corners, counter-clockwise, built from the pose by hand."""
    c, s = math.cos(psi), math.sin(psi)
    out = []
    for lx, ly in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
        px, py = lx * length / 2, ly * width / 2
        out.append((x + c * px - s * py, y + s * px + c * py))
    return out


def clip(subject: list, window: list) -> list:
    """Sutherland-Hodgman: ``subject`` clipped by the convex CCW polygon ``window``."""
    out = subject
    for k in range(len(window)):
        (ax, ay), (bx, by) = window[k], window[(k + 1) % len(window)]

        def side(p, ax=ax, ay=ay, bx=bx, by=by):
            return (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax)

        src, out = out, []
        for m in range(len(src)):
            p, q = src[m], src[(m + 1) % len(src)]
            sp, sq = side(p), side(q)
            if sp >= 0:
                out.append(p)
            if (sp >= 0) != (sq >= 0):
                t = sp / (sp - sq)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
        if not out:
            return []
    return out


def polygon_area(poly: list) -> float:
    return 0.5 * abs(
        sum(
            poly[k][0] * poly[(k + 1) % len(poly)][1] - poly[(k + 1) % len(poly)][0] * poly[k][1]
            for k in range(len(poly))
        )
    )


def point_segment(p, a, b) -> float:
    ax, ay = b[0] - a[0], b[1] - a[1]
    t = ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / (ax * ax + ay * ay)
    t = min(1.0, max(0.0, t))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def boundary_gap(pa: list, pb: list) -> float:
    """Distance between the boundaries when they do not cross (vertex to edge suffices
    for two convex polygons that do not intersect)."""
    best = math.inf
    for p, q in ((pa, pb), (pb, pa)):
        for v in p:
            for k in range(len(q)):
                best = min(best, point_segment(v, q[k], q[(k + 1) % len(q)]))
    return best


def footprints_overlap(a: tuple, b: tuple) -> bool:
    """Whether two poses ``(x, y, psi, length, width)`` overlap by more than a graze."""
    inter = clip(rectangle(*a), rectangle(*b))
    return bool(inter) and polygon_area(inter) > OVERLAP_AREA_M2
