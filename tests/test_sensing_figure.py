"""Figure 1 (render-obs) and the sensing benchmark, smoke-sized."""

import math

import numpy as np
import pytest

from lognav.sensing import BEAM_ANGLES, bench
from lognav.sensing.figure import nearest_obstacle, render_obs, render_obs_arrays


def world_scan(pose, circles, max_range=6.0):
    ang = pose[2] + BEAM_ANGLES
    dx, dy = np.cos(ang), np.sin(ang)
    scan = np.full(960, max_range)
    for cx, cy, r in circles:
        ox, oy = cx - pose[0], cy - pose[1]
        b = dx * ox + dy * oy
        disc = b * b - (ox * ox + oy * oy - r * r)
        t = b - np.sqrt(np.maximum(disc, 0.0))
        scan = np.where((disc > 0) & (t > 0), np.minimum(scan, t), scan)
    return scan.astype(np.float32)


def test_render_obs_arrays_near_obstacle(tmp_path):
    pose = np.array([1.0, 2.0, math.pi / 4])
    near = (pose[0] + 0.5 * math.cos(pose[2] + 0.3), pose[1] + 0.5 * math.sin(pose[2] + 0.3), 0.25)
    far = (pose[0] + 3.5 * math.cos(pose[2] - 0.5), pose[1] + 3.5 * math.sin(pose[2] - 0.5), 0.25)
    circles = np.array([near, far])
    scan = world_scan(pose, circles)
    beams, shape = nearest_obstacle(scan, pose, circles, np.zeros((0, 4)))
    assert shape[0] == "circle" and np.allclose(shape[1], near)
    assert beams.sum() > 20 and np.all(np.abs(BEAM_ANGLES[beams] - 0.3) < 0.6)
    out = tmp_path / "fig1.png"
    info = render_obs_arrays(scan, out, pose=pose, circles=circles, segments=np.array([[-3, 9, 7, 9]]))
    assert out.exists() and out.stat().st_size > 10_000
    assert info["nearest_range"] == pytest.approx(0.25, abs=0.01)
    assert info["nearest_bearing"] == pytest.approx(0.3, abs=0.02)
    # the near obstacle takes more pixels in the log map than in the grid map
    assert info["logmap_pixels"] > info["grid_cells"] > 0


def test_render_obs_without_geometry(tmp_path):
    scan = np.full(960, 6.0, np.float32)
    scan[400:440] = 1.5
    info = render_obs_arrays(scan, tmp_path / "f.png")
    assert info["n_beams"] == 40 and info["nearest_shape"] is None
    assert info["grid_cells"] == info["grid_marked"] > 0


def test_render_obs_world(tmp_path):
    info = render_obs("circle2", 0, 3, tmp_path / "fig1.png")
    assert (tmp_path / "fig1.png").exists() and info["nearest_range"] is not None


def test_bench_runs_and_reports():
    r = bench.run(n_robots=2, repeats=2, quiet=True)
    for name in ("logmap", "logmap_warppolar", "gridmap", "sensor", "angular"):
        assert r["encoders"][name]["maps_per_s"] > 0
    assert r["ratios"]["logmap_table_vs_warppolar"] > 0
    assert set(r["targets"]) == {"logmap_maps_per_s", "logmap_met"}
