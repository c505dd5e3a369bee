"""Observation encoders (lognav.sensing): rings, log map, codes, frame stack, goal features, registry."""

import math

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.sensing import (
    BEAM_ANGLES,
    ENCODERS,
    FrameStack,
    ObservationBuilder,
    angular,
    cell_centres,
    downsample,
    from_codes,
    get_encoder,
    goal_features,
    grid_map,
    log_map,
    log_map_codes,
    log_map_warppolar,
    log_polar_ring_codes,
    log_polar_rings,
    pixel_geometry,
    pixel_points,
    pixel_sector_ring,
    raw,
    ring_bounds,
    ring_index,
    rings_to_log_map,
    to_codes,
)
from lognav.sensing import logmap as logmap_mod

G = math.log(7.0) / 48
SECTOR = math.pi / 48


def f_bound(k: int) -> float:
    """The paper's ring bound f(g k) = e^(g k) - 1, evaluated per ring."""
    return math.exp(G * k) - 1.0


def expected_row(d: float) -> list[float]:
    """Ring values of one sector straight from the equations."""
    if not d < 6.0:
        return [0.0] * 48
    for k in range(48):
        if f_bound(k) <= d < f_bound(k + 1):
            return [0.0] * k + [1.0] + [0.5] * (47 - k)
    return [0.0] * 48  # beyond the last bound: no ring contains it


_BOUNDS32 = [np.float32(f_bound(k)) for k in range(49)]
_NEAR_BOUNDS = sorted(
    {float(v) for b in _BOUNDS32 for v in (b, np.nextafter(b, np.float32(0)), np.nextafter(b, np.float32(9)))}
)
ranges = st.one_of(
    st.floats(0.0, 6.0, width=32),
    st.sampled_from(_NEAR_BOUNDS),
    st.just(6.0),
    st.floats(6.0, 100.0, width=32),
)


def circle_scan(cx: float, cy: float, r: float, max_range: float = 6.0) -> np.ndarray:
    """``(1, 960)`` float32 scan of one circle (robot frame), ray-cast exactly."""
    dx, dy = np.cos(BEAM_ANGLES), np.sin(BEAM_ANGLES)
    b = dx * cx + dy * cy
    disc = b * b - (cx * cx + cy * cy - r * r)
    t = b - np.sqrt(np.maximum(disc, 0.0))
    return np.where((disc > 0) & (t > 0), np.minimum(t, max_range), max_range).astype(np.float32)[None]


def random_scans(seed: int, n: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    s = rng.uniform(0.0, 6.0, (n, 960)).astype(np.float32)
    s[rng.random((n, 960)) < 0.3] = 6.0
    # some smooth runs too, like real objects
    for i in range(n):
        a = rng.integers(0, 900)
        s[i, a : a + rng.integers(1, 60)] = rng.uniform(0.2, 5.9)
    return s


# ---------------------------------------------------------------- rings


def test_ring_bounds_follow_the_formula():
    b = ring_bounds()
    assert b.shape == (49,) and b.dtype == np.float64
    assert [float(v) for v in b] == [f_bound(k) for k in range(49)]
    assert b[0] == 0.0 and b[48] >= 6.0 and np.all(np.diff(b) > 0)


@settings(derandomize=True, max_examples=60, deadline=None)
@given(st.lists(st.lists(ranges, min_size=48, max_size=48), min_size=1, max_size=4))
def test_rings_follow_the_equations_exactly(rows):
    d = np.array(rows, dtype=np.float32)
    rings = log_polar_rings(d)
    assert rings.shape == (len(rows), 48, 48) and rings.dtype == np.float32
    expected = np.array([[expected_row(float(v)) for v in row] for row in d], dtype=np.float32)
    np.testing.assert_array_equal(rings, expected)
    np.testing.assert_array_equal(from_codes(log_polar_ring_codes(d)), rings)


def test_ring_index_edges():
    b = ring_bounds()
    d = np.array([0.0, b[1], np.nextafter(b[1], 0), b[47], 5.999999, 6.0, 7.0, np.nan, -0.1])
    np.testing.assert_array_equal(ring_index(d), [0, 1, 0, 47, 47, 48, 48, 48, 0])


def test_misses_mark_every_ring_free():
    d = np.full((2, 48), 6.0, np.float32)
    assert np.all(log_polar_rings(d) == 0.0)


def test_downsample_is_block_minimum():
    s = random_scans(1)
    ds = downsample(s)
    assert ds.shape == (3, 48) and ds.dtype == np.float32
    for k in range(48):
        np.testing.assert_array_equal(ds[:, k], s[:, 20 * k : 20 * k + 20].min(axis=1))
    assert downsample(s, block=40).shape == (3, 24)
    with pytest.raises(ValueError):
        downsample(s, block=7)
    s[0, 3] = np.nan
    assert downsample(s)[0, 0] == np.nanmin(s[0, :20])


def test_raw_and_angular_are_normalised_float32():
    s = random_scans(2)
    s[0, 0], s[0, 1], s[0, 2] = np.nan, np.inf, 9.0
    r, a = raw(s), angular(s)
    assert r.shape == (3, 960) and a.shape == (3, 48)
    assert r.dtype == np.float32 and a.dtype == np.float32
    assert r.min() >= 0 and r.max() <= 1 and a.min() >= 0 and a.max() <= 1
    np.testing.assert_allclose(r[1], s[1] / 6.0, rtol=1e-6)
    assert r[0, 0] == r[0, 1] == r[0, 2] == 1.0
    np.testing.assert_allclose(a[1], downsample(s)[1] / 6.0, rtol=1e-6)


# ---------------------------------------------------------------- log map: warpPolar equivalence


@settings(derandomize=True, max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_log_map_table_equals_warppolar(seed):
    scans = random_scans(seed)
    rings = log_polar_rings(downsample(scans))
    ref = log_map_warppolar(rings)
    np.testing.assert_array_equal(log_map(scans), ref)
    np.testing.assert_array_equal(from_codes(log_map_codes(scans)), ref)
    # arbitrary ring values, not only 0 / 0.5 / 1: the table is the warp itself
    any_rings = np.random.default_rng(seed).random((2, 48, 48), dtype=np.float32)
    np.testing.assert_array_equal(rings_to_log_map(any_rings), log_map_warppolar(any_rings))


def test_warppolar_call_is_the_documented_one():
    """Rebuild the reference by hand with the exact call of the module docstring."""
    rings = log_polar_rings(downsample(random_scans(7, n=1)))
    m = logmap_mod.ANGULAR_OVERSAMPLE
    polar = np.full((96 * m, 48), 0.5, np.float32)
    for j in range(96 * m):
        jj = 96 * m if j == 0 else j
        s = (96 * m - jj) // m  # bearing of row j: 3 pi / 2 - 2 pi j / (96 m)
        if s < 48:
            polar[j] = rings[0, s]
    flags = cv2.INTER_NEAREST | cv2.WARP_POLAR_LINEAR | cv2.WARP_INVERSE_MAP | cv2.WARP_FILL_OUTLIERS
    out = cv2.warpPolar(polar - 0.5, (48, 48), (23.5, 23.5), 24.0, flags) + 0.5
    np.testing.assert_array_equal(log_map_warppolar(rings)[0], out)
    np.testing.assert_array_equal(rings_to_log_map(rings)[0], out)


def test_pixel_mapping_matches_the_documented_formula():
    sector, ring = pixel_sector_ring()
    beta, rho = pixel_geometry()
    m = logmap_mod.ANGULAR_OVERSAMPLE
    s = np.floor(np.rint(m * (beta + np.pi / 2) / SECTOR) / m).astype(int)
    k = np.rint(rho / 0.5).astype(int)
    shown = (s >= 0) & (s < 48) & (k < 48)
    np.testing.assert_array_equal(sector, np.where(shown, s, -1))
    np.testing.assert_array_equal(ring, np.where(shown, k, -1))
    # the front half only: rows 0..23 (ahead), every sector present, rear half fixed
    assert np.all(sector[24:] == -1) and set(np.unique(sector[:24])) == set(range(-1, 48))
    # true bearings: a pixel shows the sector containing its bearing, or (within half a source row
    # below the sector's upper edge) the next one: sectors appear turned clockwise by 3.75 / (2 m) deg
    ideal = np.floor((beta + np.pi / 2) / SECTOR).astype(int)
    off = (sector - ideal)[sector >= 0]
    assert set(np.unique(off)) <= {0, 1} and np.mean(off == 0) >= 1 - 1 / m - 0.05
    frac = ((beta + np.pi / 2) / SECTOR)[sector >= 0]
    assert np.all(frac[off == 1] % 1 >= 1 - 1 / (2 * m) - 1e-6)
    # the disc is symmetric left / right
    assert np.array_equal(sector[:24] >= 0, sector[:24, ::-1] >= 0)


def test_orientation_heading_up_left_on_the_left():
    """Sector 0 (the robot's right) on the image's right, sector 47 on its left, sectors 23/24 on top."""
    sector, ring = pixel_sector_ring()
    ii, jj = np.mgrid[0:48, 0:48]
    for s, where in [(0, "right"), (47, "left"), (23, "top"), (24, "top")]:
        lit = sector == s
        ci, cj = ii[lit].mean(), jj[lit].mean()
        if where == "right":
            assert cj > 35 and ci > 18
        elif where == "left":
            assert cj < 12 and ci > 18
        else:
            assert ci < 10 and 20 <= cj <= 27
    assert np.all(jj[sector == 23] >= 23) and np.all(jj[sector == 24] <= 24)


def test_full_disc_span_spreads_the_sectors_over_the_whole_disc():
    """span 360 (`logmap360`): the warp of the 480-row source equals the table, every pixel of the disc
    shows a sector at twice its bearing, heading up, left on the left; twice the front half's pixels."""
    rings = np.random.default_rng(3).random((2, 48, 48), dtype=np.float32)
    np.testing.assert_array_equal(rings_to_log_map(rings, 360), log_map_warppolar(rings, 360))
    scans = random_scans(11)
    ref = log_map_warppolar(log_polar_rings(downsample(scans)), 360)
    np.testing.assert_array_equal(logmap_mod.log_map_360(scans), ref)
    np.testing.assert_array_equal(from_codes(logmap_mod.log_map_360_codes(scans)), ref)
    sector, ring = pixel_sector_ring(360)
    front, _ = pixel_sector_ring(180)
    beta, rho = pixel_geometry()
    shown = sector >= 0
    np.testing.assert_array_equal(shown, np.rint(rho / 0.5) < 48)  # only outside the disc is fixed
    assert shown.sum() == 2 * (front >= 0).sum()
    np.testing.assert_array_equal(ring, np.where(shown, np.rint(rho / 0.5), -1))
    # image angle beta = twice the bearing: the sector containing beta / 2, or the next one within half a
    # source row (the same clockwise half-row turn as span 180), modulo 48 at the bottom seam
    ideal = np.floor((beta / 2 + np.pi / 2) / SECTOR).astype(int) % 48
    off = (sector - ideal)[shown] % 48
    assert set(np.unique(off)) <= {0, 1} and np.mean(off == 0) >= 0.85
    counts = np.bincount(sector[shown], minlength=48)
    assert counts.min() >= 30 and counts.max() <= 45  # about 1780 / 48 pixels per sector
    ii, jj = np.mgrid[0:48, 0:48]
    assert ii[sector == 23].mean() < 10 and jj[sector == 23].mean() >= 23.5  # heading up, right of it 23
    assert ii[sector == 24].mean() < 10 and jj[sector == 24].mean() <= 23.5
    assert jj[sector == 36].mean() < 9 and jj[sector == 11].mean() > 38  # 45-49 deg left / right: the sides
    assert ii[sector == 0].mean() > 38 and ii[sector == 47].mean() > 38  # 90 deg: the bottom seam
    assert jj[sector == 0].mean() > jj[sector == 47].mean()
    with pytest.raises(ValueError, match="span"):
        logmap_mod.row_sectors(270)


# ---------------------------------------------------------------- log map: pictures of known obstacles


# (sector, distance) pairs whose ring has pixels in the 48 x 48 image (most pairs have none: each sector
# owns only ~18 of the image's 890 front pixels, see test_sector_obstacles_everywhere)
@pytest.mark.parametrize("s, d", [(3, 3.0), (17, 2.0), (24, 1.2), (40, 0.5), (47, 4.0)])
def test_single_obstacle_lights_the_expected_log_map_pixels(s, d):
    scan = np.full((1, 960), 6.0, np.float32)
    scan[0, 20 * s : 20 * s + 20] = d
    k = int(ring_index(np.array([d]))[0])
    img = log_map(scan)[0]
    sector, ring = pixel_sector_ring()
    beta, rho = pixel_geometry()
    in_sector = sector == s
    np.testing.assert_array_equal(img == 1.0, in_sector & (ring == k))
    assert (img == 1.0).sum() >= 1
    # lit pixels sit at the sector's true bearing and at the ring's radius (0.5 px per ring)
    lo, hi = -np.pi / 2 + s * SECTOR, -np.pi / 2 + (s + 1) * SECTOR
    half_row = SECTOR / (2 * logmap_mod.ANGULAR_OVERSAMPLE)
    lit = img == 1.0
    assert np.all((beta[lit] >= lo - half_row - 1e-3) & (beta[lit] < hi + half_row + 1e-3))
    assert np.all(np.abs(rho[lit] - k / 2) <= 0.25 + 1e-9)
    # in front of it free, behind it unknown; every other sector a miss (free); rear / outside 0.5
    assert np.all(img[in_sector & (ring < k)] == 0.0)
    assert np.all(img[in_sector & (ring > k)] == 0.5)
    assert np.all(img[(sector >= 0) & ~in_sector] == 0.0)
    assert np.all(img[sector < 0] == 0.5)


def test_sector_obstacles_everywhere():
    """Every sector, several distances: exactly the table's (sector, ring) pixels light up, in front of
    them free, behind them the sector's shadow (0.5)."""
    sector, ring = pixel_sector_ring()
    lit_any = 0
    for d in (0.3, 0.8, 1.5, 2.5, 4.0, 5.8):
        scan = np.full((48, 960), 6.0, np.float32)
        for s in range(48):
            scan[s, 20 * s : 20 * s + 20] = d
        imgs = log_map(scan)
        k = int(ring_index(np.array([d]))[0])
        for s in range(48):
            in_sector = sector == s
            np.testing.assert_array_equal(imgs[s] == 1.0, in_sector & (ring == k))
            np.testing.assert_array_equal(imgs[s] == 0.5, (sector < 0) | (in_sector & (ring > k)))
            lit_any += int((imgs[s] == 1.0).any())
            if d < 5.0:
                assert (imgs[s][in_sector] == 0.5).any()  # the shadow is always visible
    assert lit_any > 48  # many (sector, distance) pairs do light pixels


@pytest.mark.parametrize("bearing, dist", [(0.0, 1.0), (0.6, 0.5), (-1.1, 2.5), (1.3, 4.0)])
def test_circle_obstacle_appears_at_its_bearing_and_distance(bearing, dist):
    r = 0.2
    cx, cy = (dist + r) * math.cos(bearing), (dist + r) * math.sin(bearing)
    img = log_map(circle_scan(cx, cy, r))[0]
    beta, rho = pixel_geometry()
    lit = img == 1.0
    assert lit.any()
    half_width = math.asin(r / (dist + r))
    assert np.all(np.abs(beta[lit] - bearing) <= half_width + SECTOR)
    k_near = ring_index(np.array([dist]))[0]
    k_far = ring_index(np.array([math.hypot(dist + r, r)]))[0]
    assert np.all((rho[lit] >= k_near / 2 - 0.25) & (rho[lit] <= k_far / 2 + 0.25))


def _covered(img: np.ndarray, points: np.ndarray, cx: float, cy: float, r: float) -> int:
    inside = np.hypot(points[..., 0] - cx, points[..., 1] - cy) <= r
    return int((inside & (img != 0.0)).sum())


@pytest.mark.parametrize("bearing", [0.2, -0.7, 1.0])
def test_nearer_obstacles_take_more_log_map_pixels(bearing):
    """Same object (r = 0.25 m) at growing distance: fewer log-map pixels stand for it each time."""
    r = 0.25
    counts = []
    for dist in (0.3, 0.8, 1.6, 3.0):
        cx, cy = (dist + r) * math.cos(bearing), (dist + r) * math.sin(bearing)
        counts.append(_covered(log_map(circle_scan(cx, cy, r))[0], pixel_points(), cx, cy, r))
    assert all(a > b for a, b in zip(counts, counts[1:], strict=False)), counts
    # close to the robot the log map gives it more pixels than the 6 m grid map (Fig. 1)
    cx, cy = (0.3 + r) * math.cos(bearing), (0.3 + r) * math.sin(bearing)
    grid_count = _covered(grid_map(circle_scan(cx, cy, r))[0], cell_centres(), cx, cy, r)
    assert counts[0] > grid_count


def test_misses_mark_nothing_in_the_log_map():
    img = log_map(np.full((2, 960), 6.0, np.float32))
    sector, _ = pixel_sector_ring()
    assert not np.any(img == 1.0)
    assert np.all(img[:, sector >= 0] == 0.0) and np.all(img[:, sector < 0] == 0.5)


# ---------------------------------------------------------------- logmapmax (session 21 trial)

HALF_DIAGONAL = math.sqrt(0.5) + 1e-9
"""Half a pixel's diagonal (px): how far inside a pixel a covered cell can reach from its centre."""


@settings(derandomize=True, max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_max_warp_is_the_max_over_the_cells_each_pixel_covers(seed):
    """`log_map_max` = per pixel the max of its covered cells' ring values; never below `log_map` (its
    nearest cell is one of them); the codes path agrees; only the three map values appear."""
    scans = random_scans(seed)
    rings = logmap_mod.ring_image(scans).reshape(len(scans), -1)
    rings = np.concatenate([rings, np.full((len(scans), 1), 0.5, np.float32)], axis=1)
    maxed = logmap_mod.log_map_max(scans)
    cells = logmap_mod.pixel_cells()
    want = np.stack([[rings[n, c].max() for c in cells] for n in range(len(scans))]).reshape(maxed.shape)
    np.testing.assert_array_equal(maxed, want)
    assert np.all(maxed >= log_map(scans))
    np.testing.assert_array_equal(from_codes(logmap_mod.log_map_max_codes(scans)), maxed)
    assert set(np.unique(maxed)) <= {0.0, 0.5, 1.0}


def test_max_warp_draws_every_cell_and_keeps_the_layout():
    """Every (sector, ring) cell overlaps some pixel; the cells a pixel covers lie near its bearing and
    radius (within a pixel's reach); the rear half and the corners stay 0.5 for any scan."""
    cells = logmap_mod.pixel_cells()
    drawn = np.unique(np.concatenate(cells))
    np.testing.assert_array_equal(drawn, np.arange(48 * 48 + 1))  # 2304 cells + the 0.5 sentinel
    beta, rho = pixel_geometry()
    for p, c in enumerate(cells):
        c = c[c < 48 * 48]
        s, k = c // 48, c % 48
        b, r = beta.flat[p], rho.flat[p]
        assert np.all(np.abs(0.5 * k - r) <= 0.25 + HALF_DIAGONAL)  # the ring's band reaches into the pixel
        centre = -np.pi / 2 + (s + 0.5) * SECTOR
        assert np.all(np.abs(np.sin(centre - b)) * r <= HALF_DIAGONAL + SECTOR * r)
    walls = np.full((1, 960), 0.3, np.float32)  # an obstacle 0.3 m away in every direction
    img = logmap_mod.log_map_max(walls)[0]
    sector, _ = pixel_sector_ring()
    assert np.all(img[(sector < 0) & (rho > 1.5)] == 0.5)


@pytest.mark.parametrize("s, d", [(3, 0.25), (11, 0.4), (24, 0.6), (40, 1.0), (47, 3.0)])
def test_max_warp_shows_a_near_obstacle_the_nearest_warp_drops(s, d):
    """One sector's obstacle lights at least one pixel at its bearing and ring in `log_map_max`, whether
    or not `log_map` has a pixel for that cell; the rest of a miss scan stays free."""
    scan = np.full((1, 960), 6.0, np.float32)
    scan[0, 20 * s : 20 * s + 20] = d
    k = int(ring_index(np.array([d]))[0])
    img = logmap_mod.log_map_max(scan)[0]
    lit = img == 1.0
    assert lit.any()
    beta, rho = pixel_geometry()
    centre = -np.pi / 2 + (s + 0.5) * SECTOR
    assert np.all(np.abs(rho[lit] - k / 2) <= 0.25 + HALF_DIAGONAL)
    assert np.all(np.abs(np.sin(beta[lit] - centre)) * rho[lit] <= HALF_DIAGONAL + SECTOR * rho[lit])
    # a pixel that covers neither sector s nor the 0.5 sentinel shows only misses: free
    other = np.array([not np.any((c // 48 == s) | (c == 48 * 48)) for c in logmap_mod.pixel_cells()])
    assert other.sum() > 800 and np.all(img.ravel()[other] == 0.0)


# ---------------------------------------------------------------- logmaplinear (session 31 trial)


@settings(derandomize=True, max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_linear_warp_equals_warppolar_with_bilinear_flags(seed):
    """The table path equals ``cv2.warpPolar`` with INTER_LINEAR (float32 rounding); values stay in [0, 1];
    the rear half and the corners are 0.5; a pixel whose cells are all one value shows that value."""
    rng = np.random.default_rng(seed)
    rings = rng.choice(np.array([0.0, 0.5, 1.0], np.float32), size=(3, 48, 48))
    got = logmap_mod.rings_to_log_map_linear(rings)
    ref = logmap_mod.log_map_linear_warppolar(rings)
    np.testing.assert_allclose(got, ref, atol=2e-6)
    assert got.dtype == np.float32 and got.min() >= 0.0 and got.max() <= 1.0
    beta, rho = pixel_geometry()
    fixed = (np.abs(beta) > np.pi / 2 + 0.1) | (rho > 24.5)
    assert np.all(got[:, fixed] == 0.5)
    for v in (0.0, 1.0):
        flat = logmap_mod.rings_to_log_map_linear(np.full((1, 48, 48), v, np.float32))[0]
        idx, w = logmap_mod._linear_table()
        inside = (w.sum(axis=1) == 1.0).reshape(48, 48)
        np.testing.assert_allclose(flat[inside], v, atol=1e-6)
    scans = random_scans(seed % 1000)
    np.testing.assert_allclose(
        logmap_mod.log_map_linear(scans),
        logmap_mod.log_map_linear_warppolar(logmap_mod.ring_image(scans)),
        atol=2e-6,
    )


@settings(derandomize=True, max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_linear_warp_is_monotone_and_agrees_with_the_nearest_warp_on_uniform_patches(seed):
    """Weights are non-negative, so raising any cell (free -> unknown -> obstacle) never lowers a pixel;
    where the nearest-sample warp and every cell the bilinear warp blends agree, the maps agree."""
    rng = np.random.default_rng(seed)
    lo = rng.choice(np.array([0.0, 0.5, 1.0], np.float32), size=(2, 48, 48))
    hi = np.maximum(lo, rng.choice(np.array([0.0, 0.5, 1.0], np.float32), size=lo.shape))
    a, b = logmap_mod.rings_to_log_map_linear(lo), logmap_mod.rings_to_log_map_linear(hi)
    assert np.all(b >= a - 1e-6)
    idx, w = logmap_mod._linear_table()
    flat = np.concatenate([lo.reshape(2, -1), np.full((2, 1), 0.5, np.float32)], axis=1)
    vals = flat[:, idx]  # (2, pixels, 4)
    uniform = np.all((vals == vals[:, :, :1]) | (w == 0), axis=2) & (w.sum(axis=1) == 1.0)
    nearest = rings_to_log_map(lo).reshape(2, -1)
    np.testing.assert_allclose(a.reshape(2, -1)[uniform], nearest[uniform], atol=1e-6)


def test_linear_warp_draws_about_twice_the_cells():
    """The bilinear warp weighs 1,652 of the 2,304 cells (the nearest one shows 834): every sector of the
    outer rings (36-47); an obstacle cell that the nearest warp shows on no pixel changes the bilinear map."""
    idx, w = logmap_mod._linear_table()
    assert idx.shape == (48 * 48, 4) and np.all(w >= 0) and w.sum(axis=1).max() <= 1.0 + 1e-6
    cells = np.unique(idx[w > 0])
    cells = cells[cells < 48 * 48]
    assert len(cells) >= 1600 and len(np.unique(logmap_mod._table(180)[2])) <= 840
    shown = np.zeros((48, 48), bool)
    shown[cells // 48, cells % 48] = True
    assert shown[:, 36:].all()
    sector, ring = pixel_sector_ring()
    blind = 0
    for k in range(24, 48):  # sector 10's obstacle cell at ring k, against the same rings with it unknown
        scan = np.full((1, 960), 6.0, np.float32)
        scan[0, 200:220] = 0.5 * (ring_bounds(48)[k] + ring_bounds(48)[k + 1])
        rings = logmap_mod.ring_image(scan)
        assert rings[0, 10, k] == 1.0
        gone = rings.copy()
        gone[0, 10, k] = 0.5
        if shown[10, k] and not np.any((sector == 10) & (ring == k)):
            blind += 1  # the nearest warp cannot tell the two apart; the bilinear one can
            np.testing.assert_array_equal(rings_to_log_map(rings), rings_to_log_map(gone))
            lin, lin_gone = (
                logmap_mod.rings_to_log_map_linear(rings),
                logmap_mod.rings_to_log_map_linear(gone),
            )
            assert np.any(lin > lin_gone), k
    assert blind >= 8


# ---------------------------------------------------------------- logmappaper (session 44 trial)


@settings(derandomize=True, max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_paper_warp_table_equals_the_paper_codes_call(seed):
    """The table path equals ``cv2.warpPolar`` called as the paper group's ``cv2.linearPolar`` (float64
    source, centre (24, 24), radius 1.1 x the half-diagonal, bilinear, no outlier fill); every pixel's
    weights are non-negative and sum to 1, so a uniform ring image gives that value everywhere."""
    rng = np.random.default_rng(seed)
    rings = rng.choice(np.array([0.0, 0.5, 1.0], np.float32), size=(3, 48, 48))
    got = logmap_mod.rings_to_log_map_paper(rings)
    np.testing.assert_allclose(got, logmap_mod.log_map_paper_warppolar(rings), atol=2e-6)
    assert got.dtype == np.float32 and got.min() >= 0.0 and got.max() <= 1.0
    idx, w = logmap_mod._paper_table()
    assert idx.shape == (48 * 48, 4) and np.all(w >= 0)
    np.testing.assert_allclose(w.sum(axis=1), 1.0, atol=1e-6)
    for v in (0.0, 0.5, 1.0):
        flat = logmap_mod.rings_to_log_map_paper(np.full((1, 48, 48), v, np.float32))
        np.testing.assert_allclose(flat, v, atol=1e-6)
    scans = random_scans(seed % 1000)
    np.testing.assert_allclose(
        logmap_mod.log_map_paper(scans),
        logmap_mod.log_map_paper_warppolar(logmap_mod.ring_image(scans)),
        atol=2e-6,
    )


def test_paper_warp_draws_every_cell_from_0_23_to_2_5_m_and_keeps_its_orientation():
    """Rings 5-30 of every sector weigh on some pixel and change the map when their obstacle turns
    unknown (the nearest warp hides most of them); rings past 44 (4.9 m) are off the image; the heading
    sector lands left of the centre, the robot's right (sector 0) right of it (the paper code's angles)."""
    idx, w = logmap_mod._paper_table()
    cells = np.unique(idx[w > 0])
    cells = cells[cells < 48 * 48]
    shown = np.zeros((48, 48), bool)
    shown[cells // 48, cells % 48] = True
    assert shown[:, 5:31].all() and not shown[:, 45:].any() and 1600 <= len(cells) <= 1700
    bounds = ring_bounds(48)
    for s, k in ((10, 17), (30, 9), (40, 28)):  # one obstacle cell against the same rings with it unknown
        scan = np.full((1, 960), 6.0, np.float32)
        scan[0, 20 * s : 20 * s + 20] = 0.5 * (bounds[k] + bounds[k + 1])
        rings = logmap_mod.ring_image(scan)
        assert rings[0, s, k] == 1.0
        gone = rings.copy()
        gone[0, s, k] = 0.5
        assert np.any(logmap_mod.rings_to_log_map_paper(rings) > logmap_mod.rings_to_log_map_paper(gone))
    for s, side in ((24, "left"), (0, "right")):
        scan = np.full((1, 960), 6.0, np.float32)
        scan[0, 20 * s : 20 * s + 20] = 1.0
        img = logmap_mod.log_map_paper(scan)[0]
        rows, cols = np.nonzero(img > 0.5)
        assert len(cols) and (np.all(cols < 24) if side == "left" else np.all(cols > 24)), s


# ---------------------------------------------------------------- codes


def test_codes_round_trip():
    scans = random_scans(3)
    for m in (log_map(scans), grid_map(scans), log_polar_rings(downsample(scans))):
        c = to_codes(m)
        assert c.dtype == np.uint8 and set(np.unique(c)) <= {0, 1, 2}
        np.testing.assert_array_equal(from_codes(c), m)
        assert from_codes(c).dtype == np.float32
    np.testing.assert_array_equal(to_codes(np.array([0.0, 1.0, 0.5])), [0, 1, 2])
    np.testing.assert_array_equal(log_map_codes(scans), to_codes(log_map(scans)))


# ---------------------------------------------------------------- frame stack, goal, registry


def test_frame_stack_shift_and_reset():
    fs = FrameStack(k=3)
    f0 = np.arange(2 * 4, dtype=np.float32).reshape(2, 4)
    out = fs.reset(f0)
    assert out.shape == (2, 3, 4) and out.dtype == np.float32
    assert np.all(out == f0[:, None])
    f1, f2 = f0 + 100, f0 + 200
    fs.push(f1)
    out = fs.push(f2)
    np.testing.assert_array_equal(out[:, 0], f0)
    np.testing.assert_array_equal(out[:, 1], f1)
    np.testing.assert_array_equal(out[:, 2], f2)
    out[:] = -1  # returned arrays are copies
    assert fs.frames[0, 0, 0] == 0
    f3 = f0 + 300
    out = fs.push(f3, reset_mask=np.array([False, True]))
    np.testing.assert_array_equal(out[0], np.stack([f1[0], f2[0], f3[0]]))
    np.testing.assert_array_equal(out[1], np.stack([f3[1]] * 3))
    out = fs.reset(f0, mask=np.array([True, False]))
    np.testing.assert_array_equal(out[0], np.stack([f0[0]] * 3))
    np.testing.assert_array_equal(out[1], np.stack([f3[1]] * 3))
    # the first push without a reset fills the stack
    np.testing.assert_array_equal(FrameStack(3).push(f0), np.repeat(f0[:, None], 3, axis=1))


@settings(max_examples=60, deadline=None)
@given(
    k=st.integers(1, 4),
    stride=st.integers(1, 4),
    steps=st.integers(0, 14),
    restart=st.integers(0, 14),
)
def test_frame_stack_stride_takes_every_stride_th_frame_since_the_episode_start(k, stride, steps, restart):
    """Frame j of the stack at step t is the frame of step max(t - (k - 1 - j) * stride, episode start)."""
    fs = FrameStack(k, stride=stride)
    start = 0
    out = fs.reset(np.zeros((1, 2), np.float32))
    for t in range(1, steps + 1):
        reset = t == restart
        start = t if reset else start
        out = fs.push(np.full((1, 2), t, np.float32), reset_mask=np.array([reset]))
    expected = [max(steps - (k - 1 - j) * stride, start) for j in range(k)]
    assert out.shape == (1, k, 2)
    np.testing.assert_array_equal(out[0, :, 0], expected)
    assert fs.frames.shape == (1, (k - 1) * stride + 1, 2)


def test_observation_builder_passes_the_stride_and_rejects_a_bad_one():
    b = ObservationBuilder("angular", 1, 3, frame_stride=2)
    scans = np.full((1, 960), 6.0)
    poses, goals = np.zeros((1, 3)), np.ones((1, 2))
    b.reset(scans, poses, goals)
    for r in (5.0, 4.0, 3.0, 2.0):
        obs = b(np.full((1, 960), r), poses, goals)
    # steps 0..4 had ranges 6, 5, 4, 3, 2: stride 2 shows steps 0, 2, 4
    np.testing.assert_allclose(obs["frames"][0, :, 0] * 6.0, [6.0, 4.0, 2.0], rtol=1e-5)
    with pytest.raises(ValueError, match="stride"):
        FrameStack(3, stride=0)


def test_observation_builder_stacks_goal_vectors_oldest_first_and_resets_them():
    """goal_frames 3 (the paper's code): the goal input is the last three goal vectors (stride apart),
    each in the robot's frame of its own step; a reset robot starts with its current vector repeated."""
    b1 = ObservationBuilder("angular", 2, 3)
    b3 = ObservationBuilder("angular", 2, 3, frame_stride=2, goal_frames=3)
    assert b3.observation_space["goal"].shape == (9,) and b1.observation_space["goal"].shape == (3,)
    scans, goals = np.full((2, 960), 6.0), np.array([[5.0, 0.0], [0.0, 5.0]])
    poses = [np.array([[x, 0.0, 0.1 * x], [0.0, x, 0.0]]) for x in range(6)]
    o1, o3 = b1.reset(scans, poses[0], goals), b3.reset(scans, poses[0], goals)
    assert o1["goal"].shape == (2, 3) and o3["goal"].shape == (2, 9)
    np.testing.assert_array_equal(o3["goal"], np.tile(o1["goal"], 3))
    for t in range(1, 5):
        reset = np.array([False, t == 4])
        o1, o3 = b1(scans, poses[t], goals, reset), b3(scans, poses[t], goals, reset)
    want = np.concatenate([goal_features(poses[t], goals) for t in (0, 2, 4)], axis=1)  # stride 2
    np.testing.assert_array_equal(o3["goal"][0], want[0])
    np.testing.assert_array_equal(o3["goal"][1], np.tile(o1["goal"][1], 3))  # robot 1 was reset at step 4
    np.testing.assert_array_equal(o3["goal"][:, -3:], o1["goal"])  # the current vector is last
    with pytest.raises(ValueError, match="goal_frames"):
        ObservationBuilder("angular", 1, 3, goal_frames=0)


def test_goal_features_known_cases():
    poses = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, np.pi / 2], [2.0, 0.0, np.pi], [0.0, 0.0, -np.pi / 2]])
    goals = np.array([[2.0, 0.0], [1.0, 3.0], [0.0, 0.0], [1.0, 0.0]])
    gf = goal_features(poses, goals)
    assert gf.shape == (4, 3) and gf.dtype == np.float32
    np.testing.assert_allclose(gf[0], [2, 0, 0], atol=1e-6)
    np.testing.assert_allclose(gf[1], [2, 0, 0], atol=1e-6)  # goal straight ahead (facing +y)
    np.testing.assert_allclose(gf[2], [2, 0, 0], atol=1e-6)
    np.testing.assert_allclose(gf[3], [0, 1, np.pi / 2], atol=1e-6)  # facing -y, goal at +x: to the left


@settings(derandomize=True, max_examples=50, deadline=None)
@given(
    st.tuples(st.floats(-20, 20), st.floats(-20, 20), st.floats(-10, 10)),
    st.tuples(st.floats(-20, 20), st.floats(-20, 20)),
)
def test_goal_features_invert(pose, goal):
    gf = goal_features(np.array([pose]), np.array([goal]))[0].astype(np.float64)
    x, y, th = pose
    back = (x + math.cos(th) * gf[0] - math.sin(th) * gf[1], y + math.sin(th) * gf[0] + math.cos(th) * gf[1])
    np.testing.assert_allclose(back, goal, atol=1e-4)
    if math.hypot(gf[0], gf[1]) > 1e-3:
        assert abs(gf[2] - math.atan2(gf[1], gf[0])) < 1e-5


def test_registry_shapes_dtypes_and_spaces():
    assert set(ENCODERS) == {
        "logmap",
        "logpolar",
        "logmap360",
        "logmapmax",
        "logmaplinear",
        "logmappaper",
        "gridmap",
        "sensor",
        "angular",
    }
    scans = random_scans(4)
    for name, enc in ENCODERS.items():
        assert enc.name == name
        out = enc.encode(scans)
        assert out.shape == (3, *enc.frame_shape) and out.dtype == np.float32
        assert out.min() >= 0.0 and out.max() <= 1.0
        if enc.encode_codes is not None:
            np.testing.assert_array_equal(from_codes(enc.encode_codes(scans)), out)
        space = enc.observation_space()
        assert space["frames"].shape == (3, *enc.frame_shape) and space["frames"].dtype == np.float32
        assert space["goal"].shape == (3,)
    assert ENCODERS["logmap"].frame_shape == (48, 48) and ENCODERS["sensor"].frame_shape == (960,)
    assert ENCODERS["angular"].frame_shape == (48,)
    # the logpolar ablation is the log map before the warp: warping it gives the log map
    np.testing.assert_array_equal(
        rings_to_log_map(ENCODERS["logpolar"].encode(scans)), ENCODERS["logmap"].encode(scans)
    )
    with pytest.raises(KeyError, match="logmap"):
        get_encoder("nope")


@pytest.mark.parametrize("method", list(ENCODERS))
def test_observation_builder(method):
    n = 3
    ob = ObservationBuilder(method, n_robots=n)
    s0, s1 = random_scans(5), random_scans(6)
    poses = np.zeros((n, 3))
    goals = np.ones((n, 2))
    o = ob.reset(s0, poses, goals)
    assert o["frames"].shape == (n, 3, *ob.encoder.frame_shape) and o["goal"].shape == (n, 3)
    assert o["frames"].dtype == np.float32 and o["goal"].dtype == np.float32
    e0, e1 = ob.encoder.encode(s0), ob.encoder.encode(s1)
    assert np.all(o["frames"] == e0[:, None])
    o = ob(s1, poses, goals, reset_mask=np.array([False, False, True]))
    np.testing.assert_array_equal(o["frames"][0, 2], e1[0])
    np.testing.assert_array_equal(o["frames"][0, 1], e0[0])
    assert np.all(o["frames"][2] == e1[2])
    space = ob.observation_space
    for i in range(n):
        assert space.contains({"frames": o["frames"][i], "goal": o["goal"][i]})
    with pytest.raises(ValueError):
        ob(s1[:2], poses, goals)
