"""Grid map (map-based baseline): exact cell semantics against an independent slab-method reference."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.sensing import BEAM_ANGLES, cell_centres, grid_map, grid_map_codes


def reference_grid(scan: np.ndarray, window: float = 6.0, cells: int = 48, max_range: float = 6.0):
    """Per (beam, cell) ray-box intersection [t_in, t_out) by the slab method, then the rules:
    obstacle = a hit beam ends in the cell; free = a beam leaves the cell before its end (or a miss
    ends in it); unknown otherwise. ``(cells, cells)`` float32."""
    c = window / cells
    half = window / 2
    i = np.arange(cells)
    x_hi, x_lo = half - i * c, half - (i + 1) * c  # rows: forward
    y_hi, y_lo = half - i * c, half - (i + 1) * c  # columns: left
    ux, uy = np.cos(BEAM_ANGLES)[:, None], np.sin(BEAM_ANGLES)[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.stack([x_lo[None] / ux, x_hi[None] / ux])  # (2, B, cells)
        ty = np.stack([y_lo[None] / uy, y_hi[None] / uy])
    tx0, tx1 = tx.min(0), tx.max(0)
    ty0, ty1 = ty.min(0), ty.max(0)
    t_in = np.maximum(np.maximum(tx0[:, :, None], ty0[:, None, :]), 0.0)  # (B, rows, cols)
    t_out = np.minimum(tx1[:, :, None], ty1[:, None, :])
    crossed = t_out - t_in > 1e-12
    d = np.maximum(scan.astype(np.float64), 0.0)[:, None, None]
    valid = ~np.isnan(d)
    hit = d < max_range
    ends = crossed & (t_in <= d) & (d < t_out) & valid
    obstacle = (ends & hit).any(0)
    free = ((crossed & (d >= t_out) & valid) | (ends & ~hit)).any(0)
    return np.where(obstacle, 1.0, np.where(free, 0.0, 0.5)).astype(np.float32)


def end_cell(d: float, bearing: float, window: float = 6.0, cells: int = 48):
    c = window / cells
    x, y = d * math.cos(bearing), d * math.sin(bearing)
    return int(math.floor((window / 2 - x) / c)), int(math.floor((window / 2 - y) / c))


@settings(derandomize=True, max_examples=12, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from([0.0, 0.3, 0.9]))
def test_grid_map_equals_slab_reference(seed, miss_rate):
    rng = np.random.default_rng(seed)
    scan = rng.uniform(0.0, 6.5, 960).astype(np.float32)
    scan[rng.random(960) < miss_rate] = 6.0
    a = rng.integers(0, 900)
    scan[a : a + rng.integers(1, 60)] = rng.uniform(0.1, 5.0)  # an object-like run
    scan[rng.integers(0, 960)] = np.nan
    out = grid_map(scan[None])[0]
    np.testing.assert_array_equal(out, reference_grid(scan))


def test_single_obstacle_lights_the_expected_cells():
    """A wall-like object 1.5 m away spanning bearings 20-30 degrees to the left."""
    d = 1.5
    scan = np.full((1, 960), 6.0, np.float32)
    sel = (BEAM_ANGLES > math.radians(20)) & (BEAM_ANGLES < math.radians(30))
    scan[0, sel] = d
    g = grid_map(scan)[0]
    expected = {end_cell(float(scan[0, b]), float(BEAM_ANGLES[b])) for b in np.nonzero(sel)[0]}
    assert set(zip(*np.nonzero(g == 1.0), strict=True)) == expected
    assert len(expected) >= 2
    for b in np.nonzero(sel)[0][::4]:
        i, j = end_cell(0.7 * d, float(BEAM_ANGLES[b]))  # on the way: free
        assert g[i, j] == 0.0
    for deg in (23.0, 25.0, 27.0):
        i, j = end_cell(1.5 * d, math.radians(deg))  # in its shadow (away from its edges): unknown
        assert g[i, j] == 0.5
    # up-left of the centre, rear half unknown
    ii, jj = np.nonzero(g == 1.0)
    assert np.all(ii < 24) and np.all(jj < 24)
    assert np.all(g[24:] == 0.5)


def test_obstacle_straight_ahead_and_to_the_right():
    scan = np.full((1, 960), 6.0, np.float32)
    scan[0, 470:490] = 1.05  # straight ahead, 1.05 m (x = 1.05 cos(<2 deg) in [1.0, 1.125))
    scan[0, 0:5] = 2.0  # the robot's right, 2 m
    g = grid_map(scan)[0]
    assert g[15, 23] == 1.0 and g[15, 24] == 1.0  # row 15; y ~ 0: columns 23 and 24
    assert np.all(g[16:24, 23:25] == 0.0)  # free between the robot and it
    assert g[23, 24 + 16] == 1.0  # 2 m to the right: row 23 (x just above 0), column 40


def test_misses_mark_nothing_and_everything_ahead_free():
    g = grid_map(np.full((2, 960), 6.0, np.float32))
    assert not np.any(g == 1.0)
    assert np.all(g[:, :24] == 0.0) and np.all(g[:, 24:] == 0.5)


def test_window_is_configurable():
    scan = np.full((1, 960), 6.0, np.float32)
    scan[0, 470:490] = 5.0  # outside a 6 m window, inside a 12 m one
    assert not np.any(grid_map(scan)[0] == 1.0)
    g = grid_map(scan, window=12.0)[0]  # 0.25 m cells
    assert g.shape == (48, 48)
    ii, jj = np.nonzero(g == 1.0)
    assert set(ii) == {4} and set(jj) <= {23, 24}  # x in [5.0, 5.25)
    np.testing.assert_array_equal(g, reference_grid(scan[0], window=12.0))
    assert grid_map(scan, window=6.0, cells=24).shape == (1, 24, 24)


def test_shapes_dtypes_and_codes():
    scans = np.random.default_rng(0).uniform(0.2, 6.0, (5, 960)).astype(np.float32)
    g = grid_map(scans)
    c = grid_map_codes(scans)
    assert g.shape == (5, 48, 48) and g.dtype == np.float32
    assert c.shape == (5, 48, 48) and c.dtype == np.uint8
    np.testing.assert_array_equal(np.array([0.0, 1.0, 0.5], np.float32)[c], g)
    with pytest.raises(ValueError):
        grid_map(scans[0])


def test_cell_centres():
    cc = cell_centres()
    assert cc.shape == (48, 48, 2)
    np.testing.assert_allclose(cc[0, 0], [3 - 0.0625, 3 - 0.0625])
    np.testing.assert_allclose(cc[23, 24], [0.0625, -0.0625])
