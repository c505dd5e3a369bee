"""Egocentric occupancy grid of one scan (the map-based baseline, Chen et al. 2020, as reproduced by
the log-map paper's authors).

The window is ``window x window`` metres (6 m) centred on the robot, ``cells x cells`` cells (48, so
0.125 m), heading up. Cell (i, j), row i from the top, column j from the left, covers robot-frame
``x in [w/2 - (i+1) c, w/2 - i c)`` (forward) and ``y in [w/2 - (j+1) c, w/2 - j c)`` (left), with
``w = window`` and ``c = window / cells``: row 0 is the far front, the robot sits at the shared corner
of the four centre cells (23/24), its left is on the image's left.

Every beam (all 960, at `BEAM_ANGLES`) is traced exactly from the robot: the cells its segment
``[0, d)`` passes through before the cell holding its end point are free (0.0), that end cell is an
obstacle (1.0) when the beam hit something (``d < max_range``) inside the window, and every cell no
beam reached is unknown (0.5) - the rear half, the shadows behind obstacles. Obstacle wins over free
where beams disagree. A miss marks its whole in-window path free.

The cell lists are fixed in the robot frame, so each beam's ordered cells and the distances at which
it leaves them are computed once (exact ray / grid-line crossings, float64); the per-scan work is a
Numba loop. Per group of 20 beams, every cell that the group's shortest reading already passes is
freed from a precomputed union list; each beam then walks only the rest of its own list.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numba import njit

from ._conventions import (
    CODE_FREE,
    CODE_OBSTACLE,
    CODE_UNKNOWN,
    MAP_SIZE,
    MAX_RANGE,
)
from .scan import from_codes

WINDOW = 6.0
"""Default grid window side (m)."""

# the kernel frees a cell with ``code &= 1`` (unknown 2 -> 0, obstacle 1 stays): it relies on these codes
assert (CODE_FREE, CODE_OBSTACLE, CODE_UNKNOWN) == (0, 1, 2)


def _beam_cells(angle: float, window: float, cells: int) -> tuple[list[int], list[float]]:
    """Cells (flat index ``i * cells + j``) a ray from the centre crosses, in order, with exit distances."""
    half = window / 2.0
    c = window / cells
    dx, dy = np.cos(angle), np.sin(angle)
    ts = [0.0]
    t_max = np.inf
    for comp in (dx, dy):
        if abs(comp) > 1e-12:
            t_max = min(t_max, half / abs(comp))
    for comp in (dx, dy):
        if abs(comp) > 1e-12:
            k = np.arange(1, cells // 2 + 2)
            t = k * c / abs(comp)
            ts.extend(t[t < t_max].tolist())
    ts.append(t_max)
    ts = np.unique(np.asarray(ts))
    out_cells, out_exit = [], []
    for a, b in zip(ts[:-1], ts[1:], strict=True):
        if b - a <= 1e-12:
            continue
        tm = 0.5 * (a + b)
        x, y = tm * dx, tm * dy
        # floor((half - x) / c) without forming half - x, which rounds a tiny x (beams at +-90 deg
        # have cos = 6e-17) onto the row boundary
        i = cells // 2 + int(np.floor(0.5 * (cells % 2) - x / c))
        j = cells // 2 + int(np.floor(0.5 * (cells % 2) - y / c))
        if not (0 <= i < cells and 0 <= j < cells):
            continue
        flat = i * cells + j
        if out_cells and out_cells[-1] == flat:  # same cell (a crossing of a line it does not leave by)
            out_exit[-1] = float(b)
            continue
        out_cells.append(flat)
        out_exit.append(float(b))
    return out_cells, out_exit


def cell_centres(window: float = WINDOW, cells: int = MAP_SIZE) -> np.ndarray:
    """Robot-frame centre of each grid cell: ``(cells, cells, 2)`` float64 (x ahead, y left), metres."""
    c = window / cells
    i, j = np.mgrid[0:cells, 0:cells].astype(np.float64)
    return np.stack([window / 2 - (i + 0.5) * c, window / 2 - (j + 0.5) * c], axis=-1)


@lru_cache(maxsize=8)
def beam_tables(n_beams: int, window: float = WINDOW, cells: int = MAP_SIZE, group: int = 20):
    """Per-beam cell lists for beams at ``linspace(-pi/2, pi/2, n_beams)``, plus per-group unions.

    Returns a tuple of read-only arrays:

    * ``starts (n_beams + 1,) int64, cell (E,) int32, t_exit (E,) float64``: beam b's cells are
      ``cell[starts[b]:starts[b+1]]`` in order from the robot; it leaves cell e at ``t_exit[e]`` metres
      (and enters it at the previous exit, 0 for the first);
    * ``gbeams (G + 1,) int64, gstarts (G + 1,) int64, gcell (U,) int32, gexit (U,) float64``: beams
      ``gbeams[k]:gbeams[k+1]`` form group k (``group`` consecutive beams); its cells are
      ``gcell[gstarts[k]:gstarts[k+1]]`` sorted by ``gexit``, the smallest exit distance of any of its
      beams through that cell. A cell with ``gexit <= min(group's ranges)`` is free (the beam with
      that exit reaches past it), which lets the kernel skip most of the per-beam walk.
    """
    angles = np.linspace(-np.pi / 2, np.pi / 2, n_beams)
    starts = [0]
    cell_all: list[int] = []
    exit_all: list[float] = []
    per_beam = []
    for a in angles:
        cl, ex = _beam_cells(float(a), window, cells)
        per_beam.append((cl, ex))
        cell_all.extend(cl)
        exit_all.extend(ex)
        starts.append(len(cell_all))
    gbeams = list(range(0, n_beams, group)) + [n_beams]
    gstarts = [0]
    gcell: list[int] = []
    gexit: list[float] = []
    for k in range(len(gbeams) - 1):
        best: dict[int, float] = {}
        for b in range(gbeams[k], gbeams[k + 1]):
            for c, t in zip(*per_beam[b], strict=True):
                best[c] = min(t, best.get(c, np.inf))
        for c, t in sorted(best.items(), key=lambda ct: (ct[1], ct[0])):
            gcell.append(c)
            gexit.append(t)
        gstarts.append(len(gcell))
    arrs = (
        np.asarray(starts, np.int64),
        np.asarray(cell_all, np.int32),
        np.asarray(exit_all, np.float64),
        np.asarray(gbeams, np.int64),
        np.asarray(gstarts, np.int64),
        np.asarray(gcell, np.int32),
        np.asarray(gexit, np.float64),
    )
    for a in arrs:
        a.setflags(write=False)
    return arrs


@njit(cache=True, nogil=True)
def _grid_kernel(
    scans, starts, cell, t_exit, gbeams, gstarts, gcell, gexit, max_range, out
):  # pragma: no cover - compiled
    # codes: 0 free, 1 obstacle, 2 unknown; "mark free" is g &= 1 (keeps an obstacle), "obstacle" g = 1
    n = scans.shape[0]
    n_groups = gbeams.shape[0] - 1
    for r in range(n):
        g = out[r]
        g[:] = 2
        for k in range(n_groups):
            dmin = np.inf
            for b in range(gbeams[k], gbeams[k + 1]):
                d = np.float64(scans[r, b])
                if d != d:  # NaN beam: no shortcut for this group
                    dmin = 0.0
                    break
                dmin = min(dmin, max(d, 0.0))
            # every group cell some beam leaves before its own range runs out is free
            for e in range(gstarts[k], gstarts[k + 1]):
                if gexit[e] > dmin:
                    break
                g[gcell[e]] &= 1
            for b in range(gbeams[k], gbeams[k + 1]):
                d = np.float64(scans[r, b])
                if d != d:
                    continue
                d = max(d, 0.0)
                e0 = starts[b]
                e1 = starts[b + 1]
                # cells left before dmin are already free
                e = e0 + np.searchsorted(t_exit[e0:e1], dmin, side="right")
                while e < e1 and d >= t_exit[e]:
                    g[cell[e]] &= 1
                    e += 1
                if e < e1:  # the end point lies in cell e, inside the window
                    if d < max_range:
                        g[cell[e]] = 1
                    else:
                        g[cell[e]] &= 1


def grid_map_codes(
    scans: np.ndarray, window: float = WINDOW, cells: int = MAP_SIZE, max_range: float = MAX_RANGE
) -> np.ndarray:
    """Grid map as uint8 codes: ``(N, n_beams)`` metres -> ``(N, cells, cells)`` uint8
    (0 free, 1 obstacle, 2 unknown). Geometry: module docstring."""
    scans = np.ascontiguousarray(scans, dtype=np.float32)
    if scans.ndim != 2:
        raise ValueError(f"scans must be (N, n_beams), got shape {scans.shape}")
    tables = beam_tables(scans.shape[1], float(window), int(cells))
    out = np.empty((scans.shape[0], cells * cells), dtype=np.uint8)
    _grid_kernel(scans, *tables, float(max_range), out)
    return out.reshape(scans.shape[0], cells, cells)


def grid_map(
    scans: np.ndarray, window: float = WINDOW, cells: int = MAP_SIZE, max_range: float = MAX_RANGE
) -> np.ndarray:
    """Egocentric grid map: ``(N, n_beams)`` ranges in metres -> ``(N, cells, cells)`` float32 in
    {0.0 free, 1.0 obstacle, 0.5 unknown}; ``window`` m square (default 6 m, 48 cells of 0.125 m)
    centred on the robot, heading up (row 0 = ahead), the robot's left on the left."""
    return from_codes(grid_map_codes(scans, window, cells, max_range))
