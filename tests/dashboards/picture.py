"""What the dashboard's map and sparklines look like, read from screenshots.

The page publishes what its map shows (``window.cosimDashboard.drawn``: the step of the
vehicles drawn and the world -> CSS pixel transform, see ``dashboards/static/dashboard.js``).
These helpers take a screenshot of the map as the browser composited it (so a bitmap
stretched to a different CSS size shows up), project the record's vehicles for that
step with the published transform, and look at the pixels there.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass

import numpy as np
from matplotlib.path import Path as PolyPath
from PIL import Image  # matplotlib's own dependency

SCREENSHOT_ATTEMPTS = 20  # a screenshot of the map with no draw during it (10 draws/s)
COLOUR_TOL = 12  # per RGB channel: anti-aliasing, and the software rasteriser's rounding
BODY_SAMPLES = ((-0.3, 0.25), (-0.3, -0.25))  # (along, across) a vehicle / its (L, W)
# kept clear of the windscreen (front third), the reference cross on the centre, and the
# closest-pair line along the axis
OFF_ROAD_MARGIN_M = 1.0  # a point at least this far outside every lane and junction
OFF_ROAD_GRID_PX = 9  # spacing of the off-road sample grid [CSS px]
VEHICLE_CLEAR_M = 4.0  # off-road samples this far from any vehicle centre
PAIR_CLEAR_PX = 2.0  # ... and from the closest-pair line (1 px wide); vehicle samples too
LABEL_CLEAR_PX = 70.0  # ... and from its label (next to the line's midpoint)
EDGE_PX = 2  # vehicle samples this far inside the canvas

# the page's palette (dashboard.js COLOURS, dashboard.css #map background)
VEHICLE_RGB = {
    "automated": (0x1F, 0x77, 0xB4),
    "filter active": (0xFF, 0x7F, 0x0E),
    "held": (0x94, 0x67, 0xBD),
    "SUMO-driven": (0x8C, 0x8C, 0x8C),
}
BACKGROUND_RGB = (0xEE, 0xF0, 0xE8)
CARD_RGB = (0xFF, 0xFF, 0xFF)  # a gauge's card, under its transparent sparkline
SPARK_RGB = {  # sparkline canvas id -> its series colour
    "spark-spacing": (0x1D, 0x23, 0x2B),
    "spark-filter": (0xFF, 0x7F, 0x0E),
    "spark-error": (0x1F, 0x77, 0xB4),
}
SPARK_MIN_SHARE = 0.5  # of its width a sparkline's series must cover (it spans the width)


@dataclass(frozen=True)
class MapShot:
    """A screenshot of the map (``rgb``, CSS px, device scale 1) and what the page drew."""

    drawn: dict  # window.cosimDashboard.drawn at the screenshot
    frame: dict  # the frame drawn (window.cosimDashboard.last)
    rgb: np.ndarray  # (height, width, 3) uint8
    covered: list[tuple[float, float, float, float]]  # (x0, y0, x1, y1) under the map's controls

    def project(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """World [m] -> CSS pixel of the canvas, by the transform the page published."""
        d = self.drawn
        px = d["width"] / 2 + (np.asarray(x, float) - d["cx"]) * d["scale"]
        py = d["height"] / 2 - (np.asarray(y, float) - d["cy"]) * d["scale"]
        return px, py

    def world(self, px, py) -> tuple[np.ndarray, np.ndarray]:
        d = self.drawn
        x = d["cx"] + (np.asarray(px, float) - d["width"] / 2) / d["scale"]
        y = d["cy"] - (np.asarray(py, float) - d["height"] / 2) / d["scale"]
        return x, y

    def visible(self, px, py) -> np.ndarray:
        h, w = self.rgb.shape[:2]
        px, py = np.asarray(px), np.asarray(py)
        ok = (px >= EDGE_PX) & (px < w - EDGE_PX) & (py >= EDGE_PX) & (py < h - EDGE_PX)
        for x0, y0, x1, y1 in self.covered:
            ok &= ~((px >= x0) & (px <= x1) & (py >= y0) & (py <= y1))
        return ok

    def pixels(self, px, py) -> np.ndarray:
        return self.rgb[np.asarray(py).astype(int), np.asarray(px).astype(int)].astype(int)


def decode(png: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def capture(page) -> MapShot:
    """A screenshot of ``#map`` during which the page did not draw (retried).

    The page is shot whole and cut at the canvas' box (an element screenshot rounds a
    fractional box outwards)."""
    state = "window.cosimDashboard"
    for _ in range(SCREENSHOT_ATTEMPTS):
        before = page.evaluate(f"[{state}.drawn, {state}.last]")
        png = page.screenshot()
        after = page.evaluate(f"{state}.drawn.seq")
        if before[0] is not None and before[0]["seq"] == after:
            break
    else:
        raise AssertionError(f"the page drew during each of {SCREENSHOT_ATTEMPTS} screenshots")
    drawn, frame = before
    box = page.locator("#map").bounding_box()
    bar = page.locator("#viewbar").bounding_box()
    assert abs(box["width"] - drawn["width"]) <= 1 and abs(box["height"] - drawn["height"]) <= 1, (
        f"the map is {box['width']} x {box['height']} CSS px on the page, drawn for "
        f"{drawn['width']} x {drawn['height']}"
    )
    x0, y0 = round(box["x"]), round(box["y"])
    rgb = decode(png)[y0 : y0 + round(drawn["height"]), x0 : x0 + round(drawn["width"])]
    covered = [
        (bar["x"] - x0, bar["y"] - y0, bar["x"] - x0 + bar["width"], bar["y"] - y0 + bar["height"])
    ]
    return MapShot(drawn, frame, rgb, covered)


def _near(rgb: np.ndarray, colour) -> np.ndarray:
    return (np.abs(rgb - np.asarray(colour)) <= COLOUR_TOL).all(axis=-1)


def is_vehicle_colour(rgb: np.ndarray) -> np.ndarray:
    return np.logical_or.reduce([_near(rgb, c) for c in VEHICLE_RGB.values()])


def vehicle_misses(shot: MapShot, rows: dict[str, np.ndarray]) -> tuple[int, list[str]]:
    """Record rows of the drawn step (columns id, x, y, psi and the drawing size length,
    width [m]) whose body samples on the screenshot are not a vehicle colour.

    Returns ``(vehicles looked at, misses)``; a vehicle is looked at when a sample of it
    is on the canvas outside the map's controls, missed when none of those is.
    """
    s = shot.drawn["scale"]
    looked, misses = 0, []
    for k, vid in enumerate(rows["id"]):
        psi = rows["psi"][k]
        cx, cy = shot.project(rows["x"][k], rows["y"][k])
        pts = []
        for along, across in BODY_SAMPLES:
            a, c = along * rows["length"][k] * s, across * rows["width"][k] * s
            # screen y points down: heading psi (CCW from east) is (cos, -sin)
            pts.append((cx + a * math.cos(psi) + c * math.sin(psi),
                        cy - a * math.sin(psi) + c * math.cos(psi)))  # fmt: skip
        px, py = np.array(pts).T
        vis = shot.visible(px, py) & _clear_of_pair(shot, rows, px, py)
        if not vis.any():
            continue
        looked += 1
        colours = shot.pixels(px[vis], py[vis])
        if not is_vehicle_colour(colours).any():
            misses.append(
                f"{vid} at ({rows['x'][k]:.1f}, {rows['y'][k]:.1f}) m -> "
                f"px ({cx:.0f}, {cy:.0f}): {colours.tolist()}"
            )
    return looked, misses


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of points ``p`` (n, 2) to segments ``a``-``b`` (m, 2): (n, m)."""
    ab = b - a
    t = ((p[:, None, :] - a[None]) * ab[None]).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12)
    t = np.clip(t, 0.0, 1.0)
    q = a[None] + t[..., None] * ab[None]
    return np.hypot(*(p[:, None, :] - q).transpose(2, 0, 1))


def off_road_points(shot: MapShot, net: dict, rows: dict[str, np.ndarray]) -> np.ndarray:
    """Grid points of the canvas (CSS px, (n, 2)) off every lane and junction by
    OFF_ROAD_MARGIN_M, away from vehicles and from the closest-pair line and its label."""
    h, w = shot.rgb.shape[:2]
    gx, gy = np.meshgrid(np.arange(EDGE_PX, w - EDGE_PX, OFF_ROAD_GRID_PX),
                         np.arange(EDGE_PX, h - EDGE_PX, OFF_ROAD_GRID_PX))  # fmt: skip
    px, py = gx.ravel().astype(float), gy.ravel().astype(float)
    keep = shot.visible(px, py)
    px, py = px[keep], py[keep]
    wx, wy = shot.world(px, py)
    p = np.stack([wx, wy], axis=1)
    keep = np.ones(len(p), bool)
    for lane in net["lanes"]:
        shape = np.asarray(lane["shape"], float)
        d = _segment_distance(p, shape[:-1], shape[1:]).min(axis=1)
        keep &= d > lane["width"] / 2 + OFF_ROAD_MARGIN_M
    for shape in net["junctions"]:
        poly = np.asarray(shape, float)
        ring = np.vstack([poly, poly[:1]])
        keep &= ~PolyPath(poly).contains_points(p)
        keep &= _segment_distance(p, ring[:-1], ring[1:]).min(axis=1) > OFF_ROAD_MARGIN_M
    if len(rows["x"]):
        centres = np.stack([rows["x"], rows["y"]], axis=1)
        d = np.hypot(*(p[:, None, :] - centres[None]).transpose(2, 0, 1)).min(axis=1)
        keep &= d > VEHICLE_CLEAR_M
    keep &= _clear_of_pair(shot, rows, px, py, LABEL_CLEAR_PX)
    return np.stack([px[keep], py[keep]], axis=1)


def _clear_of_pair(shot: MapShot, rows, px, py, label_px: float = 0.0) -> np.ndarray:
    """Points away from the line the page draws between the closest pair (and from its
    label, within ``label_px`` of the line's midpoint)."""
    px, py = np.asarray(px, float), np.asarray(py, float)
    keep = np.ones(px.shape, bool)
    pair = (shot.frame or {}).get("gauges", {}).get("min_pair")
    ids = list(rows["id"])
    if pair and all(v in ids for v in pair):
        ends = [shot.project(rows["x"][ids.index(v)], rows["y"][ids.index(v)]) for v in pair]
        a, b = (np.array([[float(e[0]), float(e[1])]]) for e in ends)
        q = np.stack([px, py], axis=1)
        keep &= _segment_distance(q, a, b)[:, 0] > PAIR_CLEAR_PX
        mid = (a + b)[0] / 2
        keep &= np.hypot(px - mid[0], py - mid[1]) > label_px
    return keep


def off_road_hits(shot: MapShot, net: dict, rows: dict[str, np.ndarray]) -> tuple[int, list]:
    """Off-road points whose pixel is not the map's background: ``(points, hits)``."""
    pts = off_road_points(shot, net, rows)
    colours = shot.pixels(pts[:, 0], pts[:, 1])
    bad = ~_near(colours, BACKGROUND_RGB)
    return len(pts), [
        (round(float(x)), round(float(y)), c.tolist())
        for (x, y), c in zip(pts[bad], colours[bad], strict=True)
    ]


def spark_coverage(page) -> dict[str, float]:
    """Share of each sparkline's columns with a pixel at least half its series colour
    (a 1.5 px line is anti-aliased) over the white card (screenshots)."""
    out = {}
    for cid, colour in SPARK_RGB.items():
        rgb = decode(page.locator(f"#{cid}").screenshot()).astype(int)
        c = np.asarray(colour)
        half = np.abs(np.asarray(CARD_RGB) - c) / 2
        out[cid] = float((np.abs(rgb - c) <= half).all(axis=-1).any(axis=0).mean())
    return out
