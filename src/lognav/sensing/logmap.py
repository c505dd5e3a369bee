"""Cartesian logarithmic map: the log-polar ring image warped around the robot (paper, Fig. 1c).

Pipeline: scans ``(N, 960)`` -> `downsample` ``(N, 48)`` -> `log_polar_rings` ``(N, 48, 48)``
(sector x ring) -> 48 x 48 Cartesian image, robot at the centre, heading up.

The warp is OpenCV's linear-polar inverse transform (the paper's "linear-polar inverse transformation
tool in OpenCV"), called as::

    cv2.warpPolar(polar - 0.5, dsize=(48, 48), center=(23.5, 23.5), maxRadius=24.0,
                  flags=cv2.INTER_NEAREST | cv2.WARP_POLAR_LINEAR | cv2.WARP_INVERSE_MAP
                        | cv2.WARP_FILL_OUTLIERS) + 0.5

where ``polar`` (`polar_image`) is a full-circle source image of ``POLAR_ROWS = 96 * m`` angle rows by
48 ring columns. OpenCV's conventions for that source (checked in the tests): row ``j`` is the screen
angle ``phi = 2 pi j / POLAR_ROWS`` measured from the image +x axis (to the right) towards +y (down),
i.e. clockwise on screen, wrapping around; column ``c`` is the radius ``c * maxRadius / 48`` pixels;
both are sampled at the nearest row / column. Heading up means bearing ``beta`` (robot frame,
counter-clockwise) sits at ``phi = 3 pi / 2 - beta``: the heading at the top, the robot's left
(sector 47) on the image's left, its right (sector 0) on the image's right. The 48 sectors of 3.75
degrees keep their true bearings and fill the front (upper) half; the rear half is 0.5 (unknown).
Each sector is written on ``m = ANGULAR_OVERSAMPLE`` (5) consecutive rows so that the nearest-row
sampling shifts the sector edges by only half a row (3.75 / (2 m) = 0.375 degrees, clockwise)
instead of half a sector (1.875 degrees with one row per sector).
The constant border (0 after the -0.5 shift, i.e. 0.5) fills pixels outside the disc.

`log_map_360` (the `logmap360` trial, session 19) is the other reading of the paper's sentence: the same
call on a source whose rows spread the 48 sectors over the whole circle (``span=360`` in `row_sectors`,
`polar_image`, `pixel_sector_ring`), as ``cv2.warpPolar`` does with a 48-row sector x ring image. Each
sector then covers 7.5 degrees of image angle and every pixel of the disc shows a cell (1,780 pixels
against 890). The shipped `log_map` keeps the true bearings.

INTER_NEAREST, not LINEAR: every pixel keeps one of the three map values (so maps store as uint8
codes 0/1/2 and the warp is an exact lookup table), and a one-ring obstacle is not blurred to 0.75 /
0.25 against its free and unknown neighbours.

Pixel <-> (bearing, ring) mapping of the 48 x 48 result (row ``i`` from the top, column ``j`` from the
left): the robot sits at pixel coordinates (23.5, 23.5), the shared corner of the four centre pixels.
Pixel (i, j) is at ``x = 23.5 - i`` pixels forward and ``y = 23.5 - j`` pixels to the left, radius
``rho = hypot(x, y)`` px, bearing ``beta = atan2(y, x)``. It shows

* ring ``k = round(rho / 0.5)`` (48 rings over 24 px: 0.5 px per ring; ring k spans metric distances
  ``[f(gk), f(g(k+1)))``, so a pixel at radius rho px sees about ``e^(2 g rho) - 1`` metres;
  ``rho >= 23.75`` px rounds to ring 48, outside the disc -> 0.5),
* sector ``s = floor(round(m (beta + pi/2) / (pi/48)) / m)`` (rear half, s outside 0..47 -> 0.5),

with OpenCV's float32 angle and radius and its rounding deciding pixels on an edge. The map used in
training (`log_map`, `rings_to_log_map`) is a lookup table pixel -> (sector, ring) or -> 0.5, derived
once by warping an index image with exactly the call above, so it equals warpPolar bit for bit
(tested); `pixel_sector_ring` returns that table.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

from ._conventions import (
    CODE_FREE,
    CODE_OBSTACLE,
    CODE_UNKNOWN,
    MAP_SIZE,
    MAX_RANGE,
    N_RINGS,
    N_SECTORS,
    UNKNOWN,
)
from .scan import downsample, log_polar_ring_codes, log_polar_rings

ANGULAR_OVERSAMPLE = 5
"""Source rows per sector (m): sector edges are off their true bearing by at most 3.75 / (2 m) deg."""

POLAR_ROWS = 2 * N_SECTORS * ANGULAR_OVERSAMPLE
"""Angle rows of the full-circle warpPolar source image (the front half holds the 48 sectors)."""

CENTER = (MAP_SIZE / 2 - 0.5, MAP_SIZE / 2 - 0.5)
"""warpPolar centre (x, y) in pixels: the middle of the 48 x 48 image."""

MAX_RADIUS = MAP_SIZE / 2
"""warpPolar maxRadius in pixels: the disc of rings inscribes the image."""

WARP_FLAGS = cv2.INTER_NEAREST | cv2.WARP_POLAR_LINEAR | cv2.WARP_INVERSE_MAP | cv2.WARP_FILL_OUTLIERS
"""warpPolar flags (see the module docstring for the choice of INTER_NEAREST)."""


SPANS = (180, 360)
"""Image angle the 48 sectors fill, in degrees: 180 = their true bearings in the front half-disc (the
shipped log map), 360 = twice their bearings, the whole disc (`logmap360`, see `row_sectors`)."""


def row_sectors(span: int = 180) -> np.ndarray:
    """``(POLAR_ROWS,)`` int: the sector shown on each source row, -1 for the rear half.

    Row j has screen angle ``phi_j = 2 pi j / POLAR_ROWS`` (clockwise from the right).
    span 180: bearing ``beta_j = 3 pi / 2 - phi_j``; the row shows the sector containing ``beta_j``
    (half-open sectors ``[-pi/2 + s pi/48, -pi/2 + (s+1) pi/48)``), the rear rows -1.
    span 360: ``phi = 3 pi / 2 - 2 beta`` (mod 2 pi), so each sector fills 7.5 degrees of image angle,
    the heading is still up and the robot's left on the image's left, and its right (sector 0) and left
    (sector 47) meet at the bottom; no row is -1. This is what ``cv2.warpPolar`` does to a 48-row sector
    x ring source (48 rows = 360 degrees), rotated so that the heading is up, with the sector edges off
    by half a source row (0.375 degrees of image angle) instead of half a sector. Exact integer arithmetic.
    """
    m = ANGULAR_OVERSAMPLE
    j = np.arange(POLAR_ROWS)
    if span == 360:
        return ((5 * POLAR_ROWS // 4 - j) // (2 * m)) % N_SECTORS
    if span != 180:
        raise ValueError(f"span must be one of {SPANS} degrees, got {span!r}")
    j = np.where(j == 0, POLAR_ROWS, j)  # row 0 is phi = 2 pi, bearing -pi/2: sector 0
    s = (POLAR_ROWS - j) // m
    return np.where(s < N_SECTORS, s, -1)


def polar_image(rings: np.ndarray, span: int = 180) -> np.ndarray:
    """Ring images ``(N, 48, 48)`` (sector x ring) -> warpPolar sources ``(N, POLAR_ROWS, 48)`` float32.

    Rows follow OpenCV's angle convention (see `row_sectors`, `span` in degrees); rear rows are 0.5.
    """
    rings = np.asarray(rings, dtype=np.float32)
    rs = row_sectors(span)
    out = rings[:, np.maximum(rs, 0), :]
    out[:, rs < 0, :] = UNKNOWN
    return out


def log_map_warppolar(rings: np.ndarray, span: int = 180) -> np.ndarray:
    """Reference path: `polar_image` then one ``cv2.warpPolar`` call per robot (exact call in the module
    docstring). ``(N, 48, 48)`` rings -> ``(N, 48, 48)`` float32 log maps. Slower than `rings_to_log_map`,
    which equals it exactly; kept for tests, figures and the benchmark.
    """
    src = polar_image(rings, span) - np.float32(UNKNOWN)
    out = np.empty((src.shape[0], MAP_SIZE, MAP_SIZE), dtype=np.float32)
    for n in range(src.shape[0]):
        out[n] = cv2.warpPolar(src[n], (MAP_SIZE, MAP_SIZE), CENTER, MAX_RADIUS, WARP_FLAGS)
    out += np.float32(UNKNOWN)
    return out


@lru_cache(maxsize=len(SPANS))
def _table(span: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Derive pixel -> (sector, ring) by warping an index image with the same warpPolar call."""
    idx = np.arange(1, POLAR_ROWS * N_RINGS + 1, dtype=np.float32).reshape(POLAR_ROWS, N_RINGS)
    warped = cv2.warpPolar(idx, (MAP_SIZE, MAP_SIZE), CENTER, MAX_RADIUS, WARP_FLAGS)
    code = np.rint(warped).astype(np.int64) - 1  # -1: outside the disc (constant border 0)
    if not np.array_equal(code + 1, warped):  # pragma: no cover - would mean the warp interpolated
        raise RuntimeError("warpPolar did not sample the index image at whole pixels")
    row = np.where(code >= 0, code // N_RINGS, 0)
    ring = np.where(code >= 0, code % N_RINGS, -1)
    sector = np.where(code >= 0, row_sectors(span)[row], -1)
    fixed = (sector < 0) | (ring < 0)
    sector = np.where(fixed, -1, sector)
    ring = np.where(fixed, -1, ring)
    # flat source index into rings.reshape(N, 48 * 48) plus one sentinel column holding 0.5
    src = np.where(fixed, N_SECTORS * N_RINGS, sector * N_RINGS + ring).reshape(-1)
    for a in (sector, ring, src):
        a.setflags(write=False)
    return sector, ring, src


def pixel_sector_ring(span: int = 180) -> tuple[np.ndarray, np.ndarray]:
    """The lookup table: ``(48, 48)`` int arrays (sector, ring) shown by each pixel, -1 where 0.5."""
    sector, ring, _ = _table(span)
    return sector, ring


def pixel_geometry() -> tuple[np.ndarray, np.ndarray]:
    """Ideal geometry of each log-map pixel centre: ``(48, 48)`` bearing (rad, robot frame, CCW from
    the heading) and radius (pixels from the robot). See the module docstring."""
    i, j = np.mgrid[0:MAP_SIZE, 0:MAP_SIZE].astype(np.float64)
    x = CENTER[1] - i
    y = CENTER[0] - j
    return np.arctan2(y, x), np.hypot(x, y)


def _flat_with_sentinel(rings: np.ndarray, fill) -> np.ndarray:
    """``(N, 48, 48)`` ring images -> ``(N, 48 * 48 + 1)``: the cells row-major, then ``fill`` (the value
    the tables' sentinel index 2304 reads, 0.5 or its code)."""
    n = rings.shape[0]
    if rings.shape[1:] != (N_SECTORS, N_RINGS):
        raise ValueError(f"rings must be (N, {N_SECTORS}, {N_RINGS}), got shape {rings.shape}")
    flat = np.empty((n, N_SECTORS * N_RINGS + 1), dtype=rings.dtype)
    flat[:, :-1] = rings.reshape(n, N_SECTORS * N_RINGS)
    flat[:, -1] = fill
    return flat


def _apply_table(rings: np.ndarray, fill, span: int = 180) -> np.ndarray:
    flat = _flat_with_sentinel(rings, fill)
    return flat.take(_table(span)[2], axis=1).reshape(-1, MAP_SIZE, MAP_SIZE)


def pixel_points(max_range: float = MAX_RANGE) -> np.ndarray:
    """Robot-frame point each log-map pixel stands for: ``(48, 48, 2)`` float64 (x ahead, y left) in
    metres, at the pixel's bearing (`pixel_geometry`) and the middle of the ring it shows
    (`pixel_sector_ring`, bounds `ring_bounds`); NaN for the fixed (0.5) pixels. Used to count how
    many pixels an object covers."""
    from .scan import ring_bounds

    beta, _ = pixel_geometry()
    _, ring = pixel_sector_ring()
    b = ring_bounds(N_RINGS, max_range)
    k = np.maximum(ring, 0)
    dist = np.where(ring >= 0, 0.5 * (b[k] + b[k + 1]), np.nan)
    return np.stack([dist * np.cos(beta), dist * np.sin(beta)], axis=-1)


def rings_to_log_map(rings: np.ndarray, span: int = 180) -> np.ndarray:
    """Warp ring images ``(N, 48, 48)`` (sector x ring, any float values) to ``(N, 48, 48)`` float32 log
    maps with the lookup table; equals `log_map_warppolar` (same `span`) exactly."""
    return _apply_table(np.asarray(rings, dtype=np.float32), UNKNOWN, span)


def log_map(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """Logarithmic map (paper's o_l): ``(N, 960)`` ranges in metres -> ``(N, 48, 48)`` float32 in
    {0.0 free, 1.0 obstacle, 0.5 unknown}; robot at the centre, heading up (row 0 = ahead), the
    robot's left on the left; front half = the 48 sectors at their true bearings, rear half and
    pixels outside the disc 0.5.

    Pixel (row i, column j) <-> (bearing, ring): with ``x = 23.5 - i`` (px ahead), ``y = 23.5 - j``
    (px left), ``rho = hypot(x, y)``, ``beta = atan2(y, x)``, the pixel shows ring ``round(2 rho)``
    (0.5 px per ring; ring k = distances ``[e^(gk) - 1, e^(g(k+1)) - 1)`` m) of sector
    ``floor(round(5 (beta + pi/2) / (pi/48)) / 5)``; 0.5 where that sector is outside 0..47 (rear)
    or the ring is 48 (rho >= 23.75 px). Exact table: `pixel_sector_ring`; details: module docstring.
    """
    return rings_to_log_map(ring_image(scans, max_range))


def log_map_codes(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """`log_map` as uint8 codes (0 free, 1 obstacle, 2 unknown), ``(N, 48, 48)``, for compact buffers."""
    return _apply_table(ring_image_codes(scans, max_range), np.uint8(CODE_UNKNOWN))


def log_map_360(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """`log_map` with the 48 sectors spread over the whole disc (span 360, `row_sectors`): the
    `logmap360` trial, ``(N, 960)`` metres -> ``(N, 48, 48)`` float32. Every pixel shows a (sector, ring)
    cell, so each sector has about twice the front half-disc's pixels; bearings are drawn at twice their
    angle."""
    return rings_to_log_map(ring_image(scans, max_range), 360)


def log_map_360_codes(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """`log_map_360` as uint8 codes (0 free, 1 obstacle, 2 unknown), ``(N, 48, 48)``."""
    return _apply_table(ring_image_codes(scans, max_range), np.uint8(CODE_UNKNOWN), 360)


CELL_SAMPLES = (16, 8)
"""Sample points per (sector, ring) cell, (bearings, radii), that `_cell_lists` maps to pixels."""


@lru_cache(maxsize=1)
def _cell_lists() -> tuple[np.ndarray, ...]:
    """Per pixel (row-major, 48 * 48 entries): int64 flat ring-image indices (sentinel 2304 = 0.5), the
    cell `log_map` shows there first, then every other cell whose area overlaps the pixel."""
    n_b, n_r = CELL_SAMPLES
    s, k = np.mgrid[0:N_SECTORS, 0:N_RINGS]
    tb = (np.arange(n_b) + 0.5) / n_b
    tr = (np.arange(n_r) + 0.5) / n_r
    # sector s: bearings [-pi/2 + s pi/48, -pi/2 + (s + 1) pi/48); ring k: radii [0.5 k - 0.25, 0.5 k + 0.25)
    # px, the interval whose centre the nearest-sample warp reads (ring 0 starts at the robot)
    beta = -np.pi / 2 + (s[..., None, None] + tb[:, None]) * (np.pi / N_SECTORS)
    lo = np.maximum(0.5 * k - 0.25, 0.0)[..., None, None]
    hi = (0.5 * k + 0.25)[..., None, None]
    rho = lo + (hi - lo) * tr[None, :]
    x, y = rho * np.cos(beta), rho * np.sin(beta)  # px ahead, px left of the robot
    i = np.clip(np.floor(CENTER[1] + 0.5 - x), 0, MAP_SIZE - 1).astype(np.int64)
    j = np.clip(np.floor(CENTER[0] + 0.5 - y), 0, MAP_SIZE - 1).astype(np.int64)
    pix = (i * MAP_SIZE + j).reshape(N_SECTORS * N_RINGS, -1)
    cell = np.repeat(np.arange(N_SECTORS * N_RINGS), pix.shape[1])
    pairs = np.unique(np.stack([pix.reshape(-1), cell]), axis=1)  # sorted by pixel, then cell
    per_pixel = np.split(pairs[1], np.searchsorted(pairs[0], np.arange(1, MAP_SIZE * MAP_SIZE)))
    nearest = _table(180)[2]
    out = []
    for p, cells in enumerate(per_pixel):
        row = np.concatenate([nearest[p : p + 1], cells[cells != nearest[p]]])
        row.setflags(write=False)
        out.append(row)
    return tuple(out)


def pixel_cells() -> list[np.ndarray]:
    """For each pixel (row-major, 48 * 48 entries): the flat ring-image indices ``sector * 48 + ring``
    that `log_map_max` takes the max over, sorted (they include the cell `log_map` shows there; 2304 stands
    for 0.5: the rear half, outside the disc)."""
    return [np.sort(row) for row in _cell_lists()]


_RANK_OF_CODE = np.array([0, 2, 1], dtype=np.uint8)  # free 0 < unknown 1 < obstacle 2, as 0 < 0.5 < 1
_CODE_OF_RANK = np.array([CODE_FREE, CODE_UNKNOWN, CODE_OBSTACLE], dtype=np.uint8)


def _max_over_cells(rings: np.ndarray, fill) -> np.ndarray:
    flat = _flat_with_sentinel(rings, fill)
    n = flat.shape[0]
    out = np.empty((n, MAP_SIZE * MAP_SIZE), dtype=rings.dtype)
    for pixels, table in _cover_buckets():
        out[:, pixels] = flat[:, table].max(axis=2)
    return out.reshape(n, MAP_SIZE, MAP_SIZE)


@lru_cache(maxsize=1)
def _cover_buckets() -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    """`_cell_lists` grouped by the number of cells per pixel (1, <= 8, <= 16, more), each group padded to
    its own width by repeating a row's last entry (a repeat changes no max): ((pixels,), (pixels, width)) pairs.
    67 % of the pixels cover one cell; grouping makes `log_map_max` 10x faster than one 76-wide gather."""
    lists = _cell_lists()
    count = np.array([len(row) for row in lists])
    buckets = []
    for lo, hi in ((0, 1), (1, 8), (8, 16), (16, int(count.max()))):
        pixels = np.flatnonzero((count > lo) & (count <= hi))
        if pixels.size:
            sub = np.array([np.pad(lists[p], (0, hi - count[p]), mode="edge") for p in pixels])
            pixels.setflags(write=False)
            sub.setflags(write=False)
            buckets.append((pixels, sub))
    return tuple(buckets)


def log_map_max(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """The `logmapmax` trial (session 21): `log_map`'s layout, but each pixel shows the max of the
    values (0 free < 0.5 unknown < 1 obstacle) of every (sector, ring) cell whose area overlaps it, and
    of the cell `log_map` shows there. ``(N, 960)`` metres -> ``(N, 48, 48)`` float32.

    The nearest-sample warp shows 834 of the 2,304 cells, and only 4 % of the cells within 0.28 m and
    15 % within 0.28-0.63 m, so a near obstacle is often drawn by no pixel (docs/decisions.md, session
    21). Here every obstacle cell lights at least one pixel; a pixel is free only if all it covers is
    free. Where `log_map` shows obstacle, so does this map (max includes its cell).
    """
    return _max_over_cells(ring_image(scans, max_range), UNKNOWN)


def log_map_max_codes(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """`log_map_max` as uint8 codes (0 free, 1 obstacle, 2 unknown), ``(N, 48, 48)``."""
    ranks = _RANK_OF_CODE[ring_image_codes(scans, max_range)]
    return _CODE_OF_RANK[_max_over_cells(ranks, _RANK_OF_CODE[CODE_UNKNOWN])]


WARP_FLAGS_LINEAR = cv2.INTER_LINEAR | cv2.WARP_POLAR_LINEAR | cv2.WARP_INVERSE_MAP | cv2.WARP_FILL_OUTLIERS
"""The `logmaplinear` trial's flags: `WARP_FLAGS` with OpenCV's bilinear interpolation (the flag OpenCV's
own ``warpPolar`` example passes)."""


def log_map_linear_warppolar(rings: np.ndarray) -> np.ndarray:
    """Reference path of `log_map_linear`: `polar_image` then ``cv2.warpPolar(src - 0.5, ...,
    WARP_FLAGS_LINEAR) + 0.5`` per robot. rings ``(N, 48, 48)`` -> ``(N, 48, 48)`` float32."""
    src = polar_image(rings) - np.float32(UNKNOWN)
    out = np.empty((src.shape[0], MAP_SIZE, MAP_SIZE), dtype=np.float32)
    for n in range(src.shape[0]):
        out[n] = cv2.warpPolar(src[n], (MAP_SIZE, MAP_SIZE), CENTER, MAX_RADIUS, WARP_FLAGS_LINEAR)
    return out + np.float32(UNKNOWN)


@lru_cache(maxsize=1)
def _linear_table() -> tuple[np.ndarray, np.ndarray]:
    """The bilinear warp as a sparse linear map: per pixel (row-major) the flat ring-image indices
    ``(2304, K)`` int64 (sentinel 2304 pads) and their weights ``(2304, K)`` float32, such that
    ``map = 0.5 + sum_k w[p, k] (ring[idx[p, k]] - 0.5)``. Derived by warping one source image per cell
    (its 5 rows at that ring set to 1, all else 0) with exactly `log_map_linear_warppolar`'s call: the warp
    is linear in the shifted source (the rear rows and the border are 0 after the -0.5 shift)."""
    rs = row_sectors(180)
    weights = np.empty((N_SECTORS * N_RINGS, MAP_SIZE * MAP_SIZE), dtype=np.float32)
    src = np.zeros((POLAR_ROWS, N_RINGS), dtype=np.float32)
    for s in range(N_SECTORS):
        rows = rs == s
        for k in range(N_RINGS):
            src[rows, k] = 1.0
            weights[s * N_RINGS + k] = cv2.warpPolar(
                src, (MAP_SIZE, MAP_SIZE), CENTER, MAX_RADIUS, WARP_FLAGS_LINEAR
            ).reshape(-1)
            src[rows, k] = 0.0
    return _sparse_by_pixel(weights)


def _sparse_by_pixel(weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Dense warp weights ``(cells, pixels)`` -> per pixel the flat cell indices ``(pixels, K)`` int64
    (sentinel 2304 pads) and their weights ``(pixels, K)`` float32, largest first, read-only; K is the
    most cells any pixel weighs."""
    per_pixel = weights.T  # (pixels, cells)
    width = int((per_pixel != 0).sum(axis=1).max())
    order = np.argsort(-np.abs(per_pixel), axis=1, kind="stable")[:, :width]
    w = np.take_along_axis(per_pixel, order, axis=1)
    idx = np.where(w != 0, order, N_SECTORS * N_RINGS)
    for a in (idx, w):
        a.setflags(write=False)
    return idx, w


def rings_to_log_map_linear(rings: np.ndarray) -> np.ndarray:
    """Warp ring images ``(N, 48, 48)`` with the bilinear table -> ``(N, 48, 48)`` float32; equals
    `log_map_linear_warppolar` to float32 rounding (the sum's order differs)."""
    return _apply_sparse(rings, _linear_table(), shift=UNKNOWN)


def _apply_sparse(rings: np.ndarray, table: tuple[np.ndarray, np.ndarray], shift: float) -> np.ndarray:
    """``shift + sum_k w[p, k] (ring[idx[p, k]] - shift)`` per pixel for ring images ``(N, 48, 48)``
    (the sentinel cell reads 0 after the shift) -> ``(N, 48, 48)`` float32 clipped to [0, 1]."""
    idx, w = table
    flat = _flat_with_sentinel(np.asarray(rings, dtype=np.float32) - np.float32(shift), np.float32(0.0))
    out = np.einsum("npk,pk->np", flat[:, idx], w) + np.float32(shift)
    return np.clip(out, 0.0, 1.0, out=out).reshape(-1, MAP_SIZE, MAP_SIZE)


def log_map_linear(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """The `logmaplinear` trial (session 31): `log_map`'s warp with bilinear interpolation
    (`WARP_FLAGS_LINEAR`). ``(N, 960)`` metres -> ``(N, 48, 48)`` float32 in [0, 1].

    Each pixel blends the two rings around its radius (half a pixel per ring) and the two source rows
    around its angle, so an obstacle ring that the nearest-sample warp skips (every other ring along a
    ray) still shows as a grey pixel (0.75 against unknown, 0.5 against free). No uint8 codes: the
    values are not the three map values.
    """
    return rings_to_log_map_linear(ring_image(scans, max_range))


PAPER_CENTER = (MAP_SIZE / 2, MAP_SIZE / 2)
"""Warp centre (x, y) in pixels of the paper group's code (``(w / 2, h / 2)``): (24, 24)."""

PAPER_MAX_RADIUS = 1.1 * float(np.hypot(MAP_SIZE / 2, MAP_SIZE / 2))
"""Its warp radius in pixels: 1.1 x the half-diagonal, 37.3 px for the 48 rings (0.78 px per ring)."""

WARP_FLAGS_PAPER = cv2.INTER_LINEAR | cv2.WARP_POLAR_LINEAR | cv2.WARP_INVERSE_MAP
"""Its flags: ``cv2.linearPolar(img, centre, radius, cv2.WARP_INVERSE_MAP)`` interpolates bilinearly
(flag 0) and fills no outliers; OpenCV 4's ``linearPolar`` is ``warpPolar`` with the source's size and
``WARP_POLAR_LINEAR`` (OpenCV 5 dropped ``linearPolar``)."""


def log_map_paper_warppolar(rings: np.ndarray) -> np.ndarray:
    """Reference path of `log_map_paper`: the paper group's warp called per robot on the sector x ring
    image itself, as a float64 source as their code passes it. rings ``(N, 48, 48)`` -> ``(N, 48, 48)``
    float32."""
    rings = np.asarray(rings, dtype=np.float64)
    out = np.empty((rings.shape[0], MAP_SIZE, MAP_SIZE), dtype=np.float32)
    for n in range(rings.shape[0]):
        out[n] = cv2.warpPolar(
            rings[n], (MAP_SIZE, MAP_SIZE), PAPER_CENTER, PAPER_MAX_RADIUS, WARP_FLAGS_PAPER
        )
    return out


@lru_cache(maxsize=1)
def _paper_table() -> tuple[np.ndarray, np.ndarray]:
    """`log_map_paper_warppolar` as a sparse linear map: per pixel (row-major) the flat ring-image
    indices ``(2304, 4)`` int64 (sentinel 2304 pads) and weights ``(2304, 4)`` float32 with
    ``map = sum_k w[p, k] ring[idx[p, k]]``, derived by warping one one-hot float64 source per cell with
    exactly that call (the warp is linear in its source; every pixel's weights sum to 1, tested)."""
    weights = np.empty((N_SECTORS * N_RINGS, MAP_SIZE * MAP_SIZE), dtype=np.float32)
    src = np.zeros((1, N_SECTORS, N_RINGS), dtype=np.float64)
    for s in range(N_SECTORS):
        for k in range(N_RINGS):
            src[0, s, k] = 1.0
            weights[s * N_RINGS + k] = log_map_paper_warppolar(src)[0].reshape(-1)
            src[0, s, k] = 0.0
    return _sparse_by_pixel(weights)


def rings_to_log_map_paper(rings: np.ndarray) -> np.ndarray:
    """Warp ring images ``(N, 48, 48)`` with `_paper_table` -> ``(N, 48, 48)`` float32 in [0, 1]; equals
    `log_map_paper_warppolar` to float32 rounding."""
    return _apply_sparse(rings, _paper_table(), shift=0.0)


def log_map_paper(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """The `logmappaper` trial (session 44): the log map as the paper group's code draws it
    (``DRL-Navigation/img_env``, ``envs/utils/lidar_process.py``: ``down_sample(lasers, 20)``,
    ``lidar_log_map(..., 48)``, then ``cv2.linearPolar(img, (24, 24), 1.1 * hypot(24, 24),
    WARP_INVERSE_MAP)``; read in session 44, no code taken). ``(N, 960)`` metres -> ``(N, 48, 48)``
    float32 in [0, 1].

    The same ring image as `log_map` (their ring bounds and 0 / 1 / 0.5 values are ours), warped
    differently: the 48 sector rows span the whole circle (7.5 degrees of image angle each, as
    `log_map_360`), bilinearly (as `log_map_linear`), and over a radius of 37.3 px instead of 24, so
    every ring gets 0.78 px and the image holds rings 0-30 (0-2.5 m) all round and up to ring 44 (4.9 m)
    in its corners. Every cell of rings 5-30 (0.23-2.5 m) weighs on some pixel (1,633 of the 2,304 cells
    in all; `log_map` shows 834). Their
    orientation is kept: image angle ``2 pi s / 48`` clockwise from +x for sector ``s`` (0 = the robot's
    right), so the heading (sector 24) points left. No uint8 codes: the values are grey levels.
    """
    return rings_to_log_map_paper(ring_image(scans, max_range))


def ring_image(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """The log map before the warp (the `logpolar` ablation input): ``(N, 960)`` metres -> ``(N, 48, 48)``
    float32 in {0.0, 1.0, 0.5}, row = sector (0 = the robot's right), column = ring (0 = nearest).

    Every (sector, ring) cell has its own pixel, where the Cartesian warp shows only some of them (the
    front half-disc has about 890 pixels for 2,304 cells, docs/decisions.md).
    """
    return log_polar_rings(downsample(scans), N_RINGS, max_range)


def ring_image_codes(scans: np.ndarray, max_range: float = MAX_RANGE) -> np.ndarray:
    """`ring_image` as uint8 codes (0 free, 1 obstacle, 2 unknown), ``(N, 48, 48)``."""
    return log_polar_ring_codes(downsample(scans), N_RINGS, max_range)
