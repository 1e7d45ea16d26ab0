"""Reference trajectories ``r(t)`` for the tracker, and error measures against them.

A :class:`Reference` is a C2 cubic spline through samples ``(t, x, y)`` (not-a-knot
ends), which gives ``r(t)``, ``rdot(t)`` and ``rddot(t)`` anywhere in its span.

Extrapolation (documented choice): by default a reference is *not* extrapolated;
asking for ``r(t)`` past its last sample raises, and a closed-loop run ends at
``t_end - T`` so that the prediction target ``r(t + T)`` always exists. With
``extrapolate="hold-velocity"`` the reference continues past its end in a straight
line at its final velocity (and before its start at its initial velocity).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from tracker.errors import ReferenceDataError

EXTRAPOLATE = ("none", "hold-velocity")
HEADING_MIN_SPEED = 1e-3  # m/s: below this, heading comes from the path ahead
HEADING_MIN_CHORD = 0.01  # m


@dataclass(frozen=True)
class ReferenceSamples:
    """Validated samples: increasing ``t`` [s], ``x``, ``y`` [m], optional heading [rad]."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray | None = None


def validate_samples(
    t: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    heading: np.ndarray | None = None,
    source: str = "reference",
    first_row: int = 0,
    row_numbers: np.ndarray | None = None,
) -> ReferenceSamples:
    """Check finiteness, length and monotonic time; errors name the row and column.

    Rows are reported as ``row_numbers[i]`` when given (a file's own line
    numbers), else as ``first_row + i``.
    """
    cols = {"t": np.asarray(t, float), "x": np.asarray(x, float), "y": np.asarray(y, float)}
    if heading is not None:
        cols["heading"] = np.asarray(heading, float)
    n = len(cols["t"])

    def row(i: int) -> int:
        return int(row_numbers[i]) if row_numbers is not None else first_row + i

    for name, col in cols.items():
        if col.ndim != 1 or len(col) != n:
            raise ReferenceDataError(
                f"{source}: column {name!r} has {len(col)} values, expected {n} (one per row)"
            )
        bad = np.flatnonzero(~np.isfinite(col))
        if bad.size:
            raise ReferenceDataError(
                f"{source}: row {row(int(bad[0]))}, column {name!r}: "
                f"value {col[bad[0]]!r} is not a finite number"
            )
    if n < 2:
        raise ReferenceDataError(f"{source}: {n} data row(s), expected at least 2")
    dt = np.diff(cols["t"])
    bad = np.flatnonzero(dt <= 0.0)
    if bad.size:
        k = bad[0] + 1
        raise ReferenceDataError(
            f"{source}: row {row(int(k))}, column 't': time {float(cols['t'][k])!r} s is not "
            f"greater than the previous row's {float(cols['t'][k - 1])!r} s (time must increase)"
        )
    return ReferenceSamples(cols["t"], cols["x"], cols["y"], cols.get("heading"))


def load_csv(path: str | Path) -> ReferenceSamples:
    """Read a reference CSV with header ``t,x,y`` (optional ``heading``).

    Rows are numbered as in the file (the header is row 1).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")  # tolerate a byte-order mark
    except OSError as exc:
        raise ReferenceDataError(f"{path}: cannot read ({exc.strerror})") from exc
    reader = csv.reader(text.splitlines())
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise ReferenceDataError(f"{path}: empty file, expected a header 't,x,y'") from None
    missing = [c for c in ("t", "x", "y") if c not in header]
    if missing:
        raise ReferenceDataError(
            f"{path}: header {header!r} lacks column(s) "
            f"{', '.join(map(repr, missing))}; expected 't,x,y[,heading]'"
        )
    unknown = [c for c in header if c not in ("t", "x", "y", "heading")]
    if unknown:
        raise ReferenceDataError(
            f"{path}: unknown column(s) {', '.join(map(repr, unknown))}; expected 't,x,y[,heading]'"
        )
    idx = {name: header.index(name) for name in header}
    data: dict[str, list[float]] = {name: [] for name in header}
    rows_seen: list[int] = []
    for rowno, row in enumerate(reader, start=2):
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise ReferenceDataError(
                f"{path}: row {rowno} has {len(row)} fields, expected "
                f"{len(header)} ({','.join(header)})"
            )
        for name, j in idx.items():
            cell = row[j].strip()
            try:
                value = float(cell)
            except ValueError:
                raise ReferenceDataError(
                    f"{path}: row {rowno}, column {name!r}: {cell!r} is not a number"
                ) from None
            if not math.isfinite(value):
                raise ReferenceDataError(
                    f"{path}: row {rowno}, column {name!r}: value {cell!r} is not a finite number"
                )
            data[name].append(value)
        rows_seen.append(rowno)
    return validate_samples(
        np.array(data["t"]),
        np.array(data["x"]),
        np.array(data["y"]),
        np.array(data["heading"]) if "heading" in data else None,
        source=str(path),
        row_numbers=np.array(rows_seen, dtype=int),
    )


class Reference:
    """Smooth reference ``r(t)`` through samples.

    Parameters
    ----------
    samples : ReferenceSamples
        Validated samples.
    extrapolate : {"none", "hold-velocity"}
        Behaviour outside ``[t_start, t_end]`` (see module docstring).
    """

    def __init__(self, samples: ReferenceSamples, extrapolate: str = "none") -> None:
        if extrapolate not in EXTRAPOLATE:
            raise ReferenceDataError(
                f"extrapolate = {extrapolate!r}: expected one of {', '.join(EXTRAPOLATE)}"
            )
        self.samples = samples
        self.extrapolate = extrapolate
        # Imported here: scipy.interpolate costs ~0.5 s, and only `cosim track` builds a Reference.
        from scipy.interpolate import CubicSpline

        self._sx = CubicSpline(samples.t, samples.x)
        self._sy = CubicSpline(samples.t, samples.y)
        self.t_start = float(samples.t[0])
        self.t_end = float(samples.t[-1])

    @classmethod
    def from_function(
        cls, fun, t_end: float, dt: float = 0.01, extrapolate: str = "none"
    ) -> Reference:
        """Sample ``fun(t) -> (x, y)`` on ``[0, t_end]`` every ``dt`` seconds."""
        t = np.linspace(0.0, t_end, round(t_end / dt) + 1)
        x, y = fun(t)
        return cls(validate_samples(t, x, y, source="function"), extrapolate)

    def _check(self, t: np.ndarray) -> None:
        if self.extrapolate == "none":
            tol = 1e-9
            if np.any(t < self.t_start - tol) or np.any(t > self.t_end + tol):
                bad = t[(t < self.t_start - tol) | (t > self.t_end + tol)][0]
                raise ReferenceDataError(
                    f"reference asked at t = {bad:.6g} s, outside its span "
                    f"[{self.t_start:.6g}, {self.t_end:.6g}] s and extrapolate='none'"
                )

    def _eval(self, t: npt.ArrayLike, nu: int) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, float))
        self._check(t)
        tc = np.clip(t, self.t_start, self.t_end)
        out = np.stack([self._sx(tc, nu), self._sy(tc, nu)], axis=-1)
        if self.extrapolate == "hold-velocity":
            for edge, mask in ((self.t_end, t > self.t_end), (self.t_start, t < self.t_start)):
                if np.any(mask):
                    v = np.array([self._sx(edge, 1), self._sy(edge, 1)])
                    if nu == 0:
                        out[mask] += (t[mask] - edge)[:, None] * v
                    elif nu == 1:
                        out[mask] = v
                    else:
                        out[mask] = 0.0
        return out

    def position(self, t: npt.ArrayLike) -> np.ndarray:
        """``r(t)``, shape (len(t), 2) [m]."""
        return self._eval(t, 0)

    def velocity(self, t: npt.ArrayLike) -> np.ndarray:
        """``rdot(t)``, shape (len(t), 2) [m/s]."""
        return self._eval(t, 1)

    def acceleration(self, t: npt.ArrayLike) -> np.ndarray:
        """``rddot(t)``, shape (len(t), 2) [m/s^2]."""
        return self._eval(t, 2)

    def heading(self, t: float) -> float:
        """Heading [rad] at ``t``: the sample column if given, else the direction of ``rdot``."""
        if self.samples.heading is not None:
            return float(np.interp(t, self.samples.t, np.unwrap(self.samples.heading)))
        v = self.velocity(t)[0]
        if math.hypot(v[0], v[1]) > HEADING_MIN_SPEED:
            return math.atan2(v[1], v[0])
        # At (near) standstill the velocity's direction is noise: use the chord to the
        # first later sample the path has moved away from (or from the last earlier one).
        r0 = self.position(t)[0]
        ts = self.samples.t
        later = ts[ts > t]
        for tk in later:
            d = self.position(tk)[0] - r0
            if math.hypot(d[0], d[1]) > HEADING_MIN_CHORD:
                return math.atan2(d[1], d[0])
        for tk in ts[ts < t][::-1]:
            d = r0 - self.position(tk)[0]
            if math.hypot(d[0], d[1]) > HEADING_MIN_CHORD:
                return math.atan2(d[1], d[0])
        return 0.0

    def curvature(self, t: float) -> float:
        """Signed curvature [1/m] of the path at ``t`` (0 where the speed is ~0)."""
        v = self.velocity(t)[0]
        a = self.acceleration(t)[0]
        speed = math.hypot(*v)
        if speed < 1e-6:
            return 0.0
        return float((v[0] * a[1] - v[1] * a[0]) / speed**3)


def path_errors(pos: np.ndarray, path: np.ndarray, window: int) -> tuple[np.ndarray, np.ndarray]:
    """Lateral and along-track error of positions against a sampled path.

    ``pos[k]`` is compared with the polyline ``path`` (the reference sampled at the
    same instants) on the segments within ``window`` samples of ``k``, so that a
    closed or self-approaching curve never matches a far-away part of itself.

    Returns
    -------
    lateral : ndarray
        Signed distance [m] to the nearest point of the local polyline (left positive).
    longitudinal : ndarray
        Along-track offset [m] of that nearest point from the time-aligned sample
        (positive: the vehicle is ahead of its reference).
    """
    n = len(pos)
    lat = np.empty(n)
    lon = np.empty(n)
    seg_a = path[:-1]
    seg_d = np.diff(path, axis=0)
    seg_len2 = np.einsum("ij,ij->i", seg_d, seg_d)
    seg_len = np.sqrt(seg_len2)
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    for k in range(n):
        lo = max(0, k - window)
        hi = min(len(seg_a), k + window + 1)
        a = seg_a[lo:hi]
        d = seg_d[lo:hi]
        l2 = seg_len2[lo:hi]
        w = pos[k] - a
        proj = np.einsum("ij,ij->i", w, d) / np.where(l2 > 0, l2, 1.0)
        s = np.where(l2 > 0, np.clip(proj, 0.0, 1.0), 0.0)
        q = a + s[:, None] * d
        dist2 = np.einsum("ij,ij->i", pos[k] - q, pos[k] - q)
        j = int(np.argmin(dist2))
        dj = d[j]
        lj = math.sqrt(l2[j]) if l2[j] > 0 else 1.0
        cross = dj[0] * (pos[k][1] - q[j][1]) - dj[1] * (pos[k][0] - q[j][0])
        lat[k] = math.copysign(math.sqrt(dist2[j]), cross) if dist2[j] > 0 else 0.0
        lon[k] = cum[lo + j] + s[j] * lj - cum[min(k, len(cum) - 1)]
    return lat, lon
