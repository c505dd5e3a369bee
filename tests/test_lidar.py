"""Ray casting equals a brute-force float64 reference (every beam vs every primitive) on random worlds."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.sim import BEAM_ANGLES, MAX_RANGE, World
from lognav.sim.geometry import (
    points_in_convex_polygon,
    points_to_segments_distance,
    polygon_edges,
    random_convex_polygon,
)
from lognav.sim.lidar import cast_scans


def brute_force_scan(pose, circles, segments, discs, skip=-1, max_range=MAX_RANGE):
    """`(960,)` float64: for every beam, the nearest hit over every circle, disc and segment (no culling)."""
    x, y, th = pose
    ang = th + BEAM_ANGLES
    u = np.stack([np.cos(ang), np.sin(ang)], axis=1)  # (B, 2)
    best = np.full(ang.shape[0], max_range)
    allc = [c for c in circles] + [d for j, d in enumerate(discs) if j != skip]
    for cx, cy, r in allc:
        p = np.array([cx - x, cy - y])
        b = u @ p
        disc = b * b - (p @ p - r * r)
        t = b - np.sqrt(np.maximum(disc, 0))
        ok = (disc >= 0) & (t >= 0)
        best = np.where(ok & (t < best), t, best)
    for x1, y1, x2, y2 in segments:
        e = np.array([x2 - x1, y2 - y1])
        a = np.array([x1 - x, y1 - y])
        den = u[:, 0] * e[1] - u[:, 1] * e[0]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (a[0] * e[1] - a[1] * e[0]) / den
            s = (a[0] * u[:, 1] - a[1] * u[:, 0]) / den
        ok = (den != 0) & (t >= 0) & (s >= 0) & (s <= 1)
        best = np.where(ok & (t < best), t, best)
    return best


@st.composite
def random_world(draw):
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    n_c, n_p, n_w, n_d = (draw(st.integers(0, k)) for k in (6, 4, 4, 5))
    circles = np.column_stack([rng.uniform(-5, 5, (n_c, 2)), rng.uniform(0.05, 1.0, n_c)]).reshape(-1, 3)
    polys = [random_convex_polygon(rng, rng.uniform(-5, 5, 2), rng.uniform(0.1, 1.2)) for _ in range(n_p)]
    walls = np.column_stack([rng.uniform(-7, 7, (n_w, 2)), rng.uniform(-7, 7, (n_w, 2))]).reshape(-1, 4)
    discs = np.column_stack([rng.uniform(-5, 5, (n_d, 2)), np.full(n_d, 0.17)]).reshape(-1, 3)
    segs = np.concatenate([walls] + [polygon_edges(p) for p in polys]).reshape(-1, 4)
    # a robot pose clear of everything
    for _ in range(200):
        p = np.array([*rng.uniform(-4, 4, 2), rng.uniform(-np.pi, np.pi)])
        clear = np.all(np.hypot(*(circles[:, :2] - p[:2]).T) > circles[:, 2] + 0.01) and np.all(
            np.hypot(*(discs[:, :2] - p[:2]).T) > discs[:, 2] + 0.01
        )
        clear = clear and points_to_segments_distance(p[None, :2], segs)[0] > 0.01
        clear = clear and not any(points_in_convex_polygon(p[None, :2], q)[0] for q in polys)
        if clear:
            break
    else:
        p = np.array([20.0, 20.0, 0.0])
    return p, circles, segs, n_w, discs


@settings(derandomize=True, max_examples=120, deadline=None)
@given(random_world())
def test_cast_matches_brute_force(world):
    pose, circles, segs, n_walls, discs = world
    got = cast_scans(pose[None], circles, segs, discs, skip_disc=np.array([-1]), n_two_sided=n_walls)[0]
    want = brute_force_scan(pose, circles, segs, discs)
    assert got.dtype == np.float32 and got.shape == (960,)
    np.testing.assert_allclose(got, want, atol=1e-4, rtol=0)


def test_single_circle_known_ranges():
    # circle of radius 1 centred 3 m ahead: the central beam reads 2 m; a robot facing +y
    pose = np.array([[0.0, 0.0, np.pi / 2]])
    scan = cast_scans(pose, [[0.0, 3.0, 1.0]], np.zeros((0, 4)), np.zeros((0, 3)), skip_disc=np.array([-1]))[
        0
    ]
    centre = np.argmin(np.abs(BEAM_ANGLES))
    assert abs(scan[centre] - 2.0) < 1e-4
    hit = scan < MAX_RANGE
    half_width = np.arcsin(1 / 3)
    np.testing.assert_array_equal(hit, np.abs(BEAM_ANGLES) < half_width)
    assert np.all(scan[~hit] == np.float32(MAX_RANGE))


def test_behind_and_out_of_range_are_not_seen():
    pose = np.array([[0.0, 0.0, 0.0]])
    geometry = dict(circles=[[-2.0, 0.0, 0.5], [7.0, 0.0, 0.5]], segments=[[-1.0, -3.0, -1.0, 3.0]])
    scan = cast_scans(
        pose, geometry["circles"], geometry["segments"], np.zeros((0, 3)), skip_disc=np.array([-1])
    )
    assert np.all(scan == np.float32(MAX_RANGE))


def test_robots_see_each_other_but_not_themselves(world_factory):
    w = world_factory(starts=[[0, 0, 0], [2, 0, np.pi]], goals=[[5, 5], [-5, 5]])
    centre = np.argmin(np.abs(BEAM_ANGLES))
    assert abs(w.scans[0, centre] - (2 - 0.17)) < 1e-4
    assert abs(w.scans[1, centre] - (2 - 0.17)) < 1e-4
    assert (w.scans < MAX_RANGE).sum() < 2 * 960  # each sees only the other one, not its own disc


def test_world_scans_equal_reference_on_shipped_scenario():
    w = World.from_scenario("circle2", seed=3)
    g = w.geometry()
    for i in range(0, w.n, 4):
        want = brute_force_scan(w.poses[i], g.circles, g.segments, g.discs, skip=i)
        np.testing.assert_allclose(w.scans[i], want, atol=1e-4, rtol=0)
