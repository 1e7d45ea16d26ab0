"""``cosim.safety.footprint``: the centre distances and the rectangle-overlap test behind
the reports' "no collision" claim (``pair_distances``, ``overlapping``).

Convention under test: a footprint is a *closed* rectangle (length x width, centred at
the centre of gravity, along the heading), so two footprints that touch (share an edge
or a point) overlap; a gap of a hair (1e-6 m) separates them.

The property test compares ``overlapping`` with an independent implementation written
in ``footprint_testlib.py``: the intersection polygon of the two rectangles by
Sutherland-Hodgman clipping (its area) and the distance between the two boundaries
(vertex to segment). No code is shared with ``cosim/safety/footprint.py`` (corners are
built there from the pose by hand).

Broken variants, each tried once on ``cosim/safety/footprint.py`` and reverted:

* only the first rectangle's axes in ``overlapping`` (``for ps in (psi[ii],)``): fails
  ``test_separated_only_along_the_second_rectangles_axis`` and the clipping property;
* ``<=`` instead of ``<`` in the separation test (touching counts as separate): fails
  the edge-to-edge and corner-to-corner touching cases;
* half-lengths swapped with half-widths in ``corners``: fails the touching, rotated
  and property cases;
* ``pair_distances`` keeping pairs with *both* vehicles automated (``&``): fails
  ``test_pair_distances_keeps_pairs_with_an_automated_vehicle``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from footprint_testlib import boundary_gap, clip, polygon_area, rectangle
from hypothesis import assume, event, given, settings
from hypothesis import strategies as st

from cosim.safety.footprint import overlapping, pair_distances

LENGTH_M, WIDTH_M = 4.8, 1.8  # the scenarios' passenger car
HAIR_M = 1.0e-6  # a gap this small must still separate two footprints
DIST_TOL_M = 1.0e-12  # pair_distances vs the hand-computed hypot (roundoff)
# Property: poses whose boundaries are closer than this (gap) or whose intersection is
# smaller than this (area) are grazing; there the closed/open distinction and roundoff
# decide, so the property does not judge them (the touching cases above do).
GRAZE_GAP_M = 1.0e-7
GRAZE_AREA_M2 = 1.0e-7


def _pair(x0, y0, psi0, x1, y1, psi1, size0=(LENGTH_M, WIDTH_M), size1=(LENGTH_M, WIDTH_M)):
    """``overlapping`` for one pair of poses (x, y [m], psi [rad]); returns a bool."""
    xy = np.array([[x0, y0], [x1, y1]], dtype=float)
    psi = np.array([psi0, psi1], dtype=float)
    length = np.array([size0[0], size1[0]], dtype=float)
    width = np.array([size0[1], size1[1]], dtype=float)
    (hit,) = overlapping(xy, psi, length, width, np.array([0]), np.array([1]))
    return bool(hit)


# --- touching ---------------------------------------------------------------------------
def test_touching_edge_to_edge_overlaps_and_a_hair_apart_does_not() -> None:
    """Axis-aligned, nose to tail (x) and side by side (y): exact contact is an overlap
    (closed rectangles), a 1e-6 m gap is not, a 1e-6 m penetration is."""
    for dx, dy in ((LENGTH_M, 0.0), (0.0, WIDTH_M), (LENGTH_M, 1.0)):  # last: partial edge
        assert _pair(0, 0, 0, dx, dy, 0), (dx, dy)
        ex, ey = (HAIR_M if dx else 0.0), (HAIR_M if dy and not dx else 0.0)
        assert not _pair(0, 0, 0, dx + ex, dy + ey, 0), (dx, dy, "gap")
        assert _pair(0, 0, 0, dx - ex, dy - ey, 0), (dx, dy, "penetration")
    # the same contacts with the pair in the other order and mirrored
    assert _pair(LENGTH_M, 0, 0, 0, 0, 0)
    assert _pair(0, 0, 0, -LENGTH_M, 0, math.pi)  # heading pi: same rectangle, reversed


def test_touching_corner_to_corner_overlaps() -> None:
    """Diagonal neighbours sharing one corner point (2.4, 0.9) overlap; a hair apart
    along either axis they do not."""
    assert _pair(0, 0, 0, LENGTH_M, WIDTH_M, 0)
    assert not _pair(0, 0, 0, LENGTH_M + HAIR_M, WIDTH_M, 0)
    assert not _pair(0, 0, 0, LENGTH_M, WIDTH_M + HAIR_M, 0)


def test_corner_of_a_rotated_rectangle_touching_an_edge() -> None:
    """B at 45 degrees with its leftmost corner on the middle of A's front edge
    (2.4, 0): B's centre is at (2.4 + (L + W) / (2 sqrt 2), (L - W) / (2 sqrt 2)) and both
    of B's edges leave that corner to the right. Contact overlaps (checked at 1e-9 m
    penetration, since the corner is not exactly representable), a 1e-6 m gap separates."""
    c = math.sqrt(0.5)
    x_touch = 0.5 * LENGTH_M + c * (LENGTH_M + WIDTH_M) / 2
    y_corner_at_0 = c * (LENGTH_M - WIDTH_M) / 2
    assert _pair(0, 0, 0, x_touch - 1.0e-9, y_corner_at_0, math.pi / 4)
    assert not _pair(0, 0, 0, x_touch + HAIR_M, y_corner_at_0, math.pi / 4)
    assert _pair(0, 0, 0, x_touch - HAIR_M, y_corner_at_0, math.pi / 4)


# --- rotation ---------------------------------------------------------------------------
def test_overlapping_only_because_of_the_rotation() -> None:
    """B centred 2.5 m to the left of A: at heading 0 separated along y (0.9 + 0.9 <
    2.5); rotated by 45 deg its lowest corner is at y = 2.5 - (L + W) / (2 sqrt 2) =
    0.17 m, x = -1.06 m, inside A: overlaps."""
    y = 2.5
    assert not _pair(0, 0, 0, 0, y, 0)
    assert _pair(0, 0, 0, 0, y, math.pi / 4)
    assert _pair(0, y, math.pi / 4, 0, 0, 0)  # the same pair, in the other order


def test_separated_only_along_a_rotated_axis() -> None:
    """Two 45-degree cars side by side along their common normal: their axis-aligned
    bounding boxes overlap (so a check on A's world axes alone would report a hit), but
    the gap along their own lateral axis is 0.2 m: separated."""
    c = math.sqrt(0.5)
    gap = 0.2
    offset = WIDTH_M + gap  # centre distance along the common normal (-sin, cos)
    x1, y1 = -c * offset, c * offset
    assert not _pair(0, 0, math.pi / 4, x1, y1, math.pi / 4)
    assert _pair(0, 0, math.pi / 4, -c * (WIDTH_M - gap), c * (WIDTH_M - gap), math.pi / 4)


def test_separated_only_along_the_second_rectangles_axis() -> None:
    """B at 45 degrees, its rear edge facing A's front-left corner (2.4, 0.9) 0.2 m away
    along B's heading (c, c). On A's own axes the projections overlap (B spans x >= 1.91,
    y >= 0.41), so only B's axis separates them: a check that used one rectangle's axes
    would report a hit in one of the two orders."""
    c = math.sqrt(0.5)
    gap = 0.2
    along = 0.5 * LENGTH_M + gap
    xb, yb = 0.5 * LENGTH_M + c * along, 0.5 * WIDTH_M + c * along
    assert not _pair(0, 0, 0, xb, yb, math.pi / 4)
    assert not _pair(xb, yb, math.pi / 4, 0, 0, 0)
    along = 0.5 * LENGTH_M - gap  # 0.2 m into A's corner instead
    xb, yb = 0.5 * LENGTH_M + c * along, 0.5 * WIDTH_M + c * along
    assert _pair(0, 0, 0, xb, yb, math.pi / 4)


def test_crossing_at_right_angles_in_a_plus_sign() -> None:
    """Same centre, headings 0 and 90 deg (a plus sign): no corner of either lies inside
    the other, yet they overlap (a corner-containment check would miss it)."""
    assert _pair(0, 0, 0, 0, 0, math.pi / 2)
    assert _pair(0, 0, 0, 0.5, -0.3, math.pi / 2)


# --- nested -----------------------------------------------------------------------------
def test_one_rectangle_inside_another() -> None:
    """A 1 x 0.5 m rectangle fully inside a car (no edges cross), in either order and
    rotated inside it: overlaps."""
    small = (1.0, 0.5)
    assert _pair(0, 0, 0, 0.3, 0.1, 0, size1=small)
    assert _pair(0.3, 0.1, 0, 0, 0, 0, size0=small)
    assert _pair(0, 0, 0.2, 0.5, 0.0, 1.0, size1=small)
    assert _pair(1.0, 1.0, 0.0, 1.0, 1.0, 0.0)  # identical poses


# --- pair_distances ---------------------------------------------------------------------
def test_pair_distances_keeps_pairs_with_an_automated_vehicle() -> None:
    """Pairs (i < j) with at least one automated vehicle and their centre distances,
    against a double loop; the pair of two SUMO-driven vehicles is left out."""
    xy = np.array([[0.0, 0.0], [3.0, 4.0], [10.0, 0.0], [10.0, 1.0]])
    automated = np.array([True, False, False, True])
    ii, jj, d = pair_distances(xy, automated)
    want = {}
    for i in range(4):
        for j in range(i + 1, 4):
            if automated[i] or automated[j]:
                want[(i, j)] = math.hypot(*(xy[i] - xy[j]))
    got = {(int(i), int(j)): float(x) for i, j, x in zip(ii, jj, d, strict=True)}
    assert set(got) == set(want) == {(0, 1), (0, 2), (0, 3), (1, 3), (2, 3)}
    for k, v in want.items():
        assert got[k] == pytest.approx(v, abs=DIST_TOL_M)
    assert got[(0, 1)] == pytest.approx(5.0, abs=DIST_TOL_M)
    ii, jj, d = pair_distances(xy, np.zeros(4, dtype=bool))
    assert ii.size == jj.size == d.size == 0


def test_no_pairs_no_overlaps() -> None:
    empty = np.zeros(0, dtype=int)
    xy = np.zeros((1, 2))
    one = np.ones(1)
    assert overlapping(xy, np.zeros(1), one, one, empty, empty).shape == (0,)


# --- independent implementation (footprint_testlib) -------------------------------
poses = st.tuples(
    st.floats(-7.0, 7.0),  # x [m]
    st.floats(-4.0, 4.0),  # y [m]
    st.floats(-math.pi, math.pi),  # psi [rad]
    st.floats(0.5, 6.0),  # length [m]
    st.floats(0.5, 2.5),  # width [m]
)


@settings(max_examples=400)
@given(a=poses, b=poses)
def test_overlapping_agrees_with_polygon_clipping(a, b) -> None:
    """Over random poses and sizes: overlapping iff the clipped intersection has positive
    area; grazing poses (gap and area below the graze tolerances) are not judged."""
    ra, rb = rectangle(0.0, 0.0, a[2], a[3], a[4]), rectangle(*b)
    inter = clip(ra, rb)
    area = polygon_area(inter) if inter else 0.0
    gap = 0.0 if area > 0.0 else boundary_gap(ra, rb)
    assume(area > GRAZE_AREA_M2 or gap > GRAZE_GAP_M)
    expected = area > GRAZE_AREA_M2
    event("overlap" if expected else "apart")
    got = _pair(0.0, 0.0, a[2], b[0], b[1], b[2], size0=(a[3], a[4]), size1=(b[3], b[4]))
    assert got == expected, (a, b, area, gap)


@settings(max_examples=50)
@given(
    st.lists(
        st.tuples(st.floats(-20, 20), st.floats(-20, 20), st.floats(-math.pi, math.pi)),
        min_size=2,
        max_size=8,
    )
)
def test_many_pairs_in_one_call_match_single_pairs(vehicles) -> None:
    """The vectorised call over every pair equals the one-pair calls (no mixing of rows)."""
    xy = np.array([(x, y) for x, y, _ in vehicles])
    psi = np.array([p for _, _, p in vehicles])
    n = len(vehicles)
    length, width = np.full(n, LENGTH_M), np.full(n, WIDTH_M)
    ii, jj = np.triu_indices(n, 1)
    many = overlapping(xy, psi, length, width, ii, jj)
    for p, (i, j) in enumerate(zip(ii, jj, strict=True)):
        assert many[p] == _pair(*xy[i], psi[i], *xy[j], psi[j])
