"""Our own safety checks of a world snapshot (independent of SUMO's collision check).

* spacing: centre-of-gravity distance of every pair that involves an automated
  vehicle (the 5 m spec of the safety layer);
* footprint overlap: the vehicles' rectangles (length x width, centred at the
  centre of gravity, along the heading) intersect, by the separating-axis test.
"""

from __future__ import annotations

import numpy as np


def pair_distances(
    xy: np.ndarray, automated: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Index pairs ``(i, j)``, ``i < j``, with at least one automated vehicle, and distances.

    Parameters
    ----------
    xy : (M, 2) ndarray
        Centre-of-gravity positions [m].
    automated : (M,) bool ndarray

    Returns
    -------
    ii, jj : (P,) int ndarray
    d : (P,) ndarray
        Distances [m].
    """
    M = xy.shape[0]
    ii, jj = np.triu_indices(M, 1)
    keep = automated[ii] | automated[jj]
    ii, jj = ii[keep], jj[keep]
    d = np.hypot(xy[ii, 0] - xy[jj, 0], xy[ii, 1] - xy[jj, 1])
    return ii, jj, d


def corners(xy: np.ndarray, psi: np.ndarray, length: np.ndarray, width: np.ndarray) -> np.ndarray:
    """Rectangle corners (M, 4, 2) [m], counter-clockwise."""
    c, s = np.cos(psi), np.sin(psi)
    hl, hw = 0.5 * np.asarray(length), 0.5 * np.asarray(width)
    lx = np.stack([hl, -hl, -hl, hl], -1)  # (M, 4)
    ly = np.stack([hw, hw, -hw, -hw], -1)
    x = xy[:, 0, None] + c[:, None] * lx - s[:, None] * ly
    y = xy[:, 1, None] + s[:, None] * lx + c[:, None] * ly
    return np.stack([x, y], -1)


def overlapping(
    xy: np.ndarray,
    psi: np.ndarray,
    length: np.ndarray,
    width: np.ndarray,
    ii: np.ndarray,
    jj: np.ndarray,
) -> np.ndarray:
    """True for each pair ``(ii[p], jj[p])`` whose footprints intersect (separating axes)."""
    if len(ii) == 0:
        return np.zeros(0, dtype=bool)
    C = corners(xy, psi, length, width)
    A, B = C[ii], C[jj]  # (P, 4, 2)
    axes = []
    for ps in (psi[ii], psi[jj]):
        axes.append(np.stack([np.cos(ps), np.sin(ps)], -1))
        axes.append(np.stack([-np.sin(ps), np.cos(ps)], -1))
    separated = np.zeros(len(ii), dtype=bool)
    for ax in axes:  # (P, 2)
        pa = np.einsum("pkd,pd->pk", A, ax)
        pb = np.einsum("pkd,pd->pk", B, ax)
        separated |= (pa.max(1) < pb.min(1)) | (pb.max(1) < pa.min(1))
    return ~separated


def _point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances [m] of points p (..., 2) to segments a-b (..., 2)."""
    ab = b - a
    sq = np.maximum(np.einsum("...d,...d->...", ab, ab), 1e-12)
    u = np.clip(np.einsum("...d,...d->...", p - a, ab) / sq, 0.0, 1.0)
    return np.linalg.norm(a + u[..., None] * ab - p, axis=-1)


def footprint_gaps(
    xy: np.ndarray,
    psi: np.ndarray,
    length: np.ndarray,
    width: np.ndarray,
    ii: np.ndarray,
    jj: np.ndarray,
) -> np.ndarray:
    """Distance [m] between the footprints of each pair ``(ii[p], jj[p])``; 0 where they
    overlap. For two cars side by side it is their lateral gap."""
    if len(ii) == 0:
        return np.zeros(0)
    C = corners(xy, psi, np.asarray(length, float), np.asarray(width, float))
    A, B = C[ii], C[jj]  # (P, 4, 2)
    gaps = np.full(len(ii), np.inf)
    for P, Q in ((A, B), (B, A)):
        q0, q1 = Q, np.roll(Q, -1, axis=1)  # the 4 edges of Q
        d = _point_segment(P[:, :, None, :], q0[:, None, :, :], q1[:, None, :, :])  # (P, 4, 4)
        gaps = np.minimum(gaps, d.reshape(len(ii), -1).min(axis=1))
    hit = overlapping(xy, psi, np.asarray(length, float), np.asarray(width, float), ii, jj)
    return np.where(hit, 0.0, gaps)
