"""lognav.sim.geodesic: shortest paths among walls, against hand-computed ones, and its metric properties."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.sim import World
from lognav.sim.geodesic import Geodesic, min_wall_distance, segments_distance

R = 0.17
GAP_WALL = np.array([[0.0, 0.5, 0.0, 6.0], [0.0, -0.5, 0.0, -6.0]])  # x = 0, a 1 m gap at |y| < 0.5


def test_segments_distance_crossing_parallel_and_apart():
    walls = np.array([[0.0, -1.0, 0.0, 1.0]])
    d = segments_distance([[-1, 0], [-1, 2], [-3, 0], [1, -1]], [[1, 0], [1, 2], [-2, 0], [1, 1]], walls)
    np.testing.assert_allclose(d[:, 0], [0.0, 1.0, 2.0, 1.0])


def test_no_walls_is_the_straight_line():
    g = Geodesic(np.zeros((0, 4)), R)
    np.testing.assert_allclose(g.distance([[0, 0], [1, 1]], [[3, 4], [1, 2]]), [5.0, 1.0])


def test_round_a_wall_end_through_a_gap():
    g = Geodesic(GAP_WALL, R)
    through = g.distance([[-2.0, 3.0]], [[2.0, 3.0]])[0]
    # exact: two tangents to the circle of radius R round the wall end (0, 0.5) and the arc between them
    d = np.hypot(2.0, 2.5)
    arc = 2 * (np.arctan2(2.5, 2.0) - np.arccos(R / d) + np.pi / 2)  # from tangent point to tangent point
    exact = 2 * np.sqrt(d**2 - R**2) + R * arc
    assert exact <= through < exact + 0.01  # the 16-gon adds under 1 cm
    assert g.distance([[-2.0, 0.0]], [[2.0, 0.0]])[0] == pytest.approx(4.0)  # straight through the gap
    point = Geodesic(GAP_WALL, 0.0).distance([[-2.0, 3.0]], [[2.0, 3.0]])[0]
    assert 2 * np.hypot(2.0, 2.5) <= point < 2 * np.hypot(2.0, 2.5) + 0.02  # a point passes 1 cm off the end


def test_a_gap_narrower_than_the_disc_is_closed_and_a_closed_box_unreachable():
    slit = np.array([[0.0, 0.15, 0.0, 6.0], [0.0, -0.15, 0.0, -6.0]])
    assert Geodesic(slit, R).distance([[-2.0, 0.0]], [[2.0, 0.0]])[0] > 2 * np.hypot(2.0, 6.0)
    assert Geodesic(slit, 0.0).distance([[-2.0, 0.0]], [[2.0, 0.0]])[0] == pytest.approx(4.0)
    box = np.array([[1, 1, 3, 1], [3, 1, 3, 3], [3, 3, 1, 3], [1, 3, 1, 1]], dtype=float)
    assert Geodesic(box, R).distance([[-2.0, 0.0]], [[2.0, 2.0]])[0] == np.inf


def test_tables_kept_by_the_caller_give_the_same_distances():
    w = World.from_scenario("env_a_narrow", seed=1)
    g = Geodesic(w.walls, 0.0, bounds=w.scenario.bounds)
    tables = np.stack([g.to_goal(goal) for goal in w.goals])
    np.testing.assert_array_equal(
        g.distance(w.poses[:, :2], w.goals, tables), g.distance(w.poses[:, :2], w.goals)
    )
    # every robot's goal is across the channel: the path is longer than the straight line, and finite
    straight = np.hypot(*(w.goals - w.poses[:, :2]).T)
    d = g.distance(w.poses[:, :2], w.goals)
    assert np.all(np.isfinite(d)) and np.all(d >= straight - 1e-9)


NARROW = World.from_scenario("env_a_narrow", seed=0)
NARROW_GEO = Geodesic(NARROW.walls, 0.0, bounds=NARROW.scenario.bounds)
free_x = st.floats(-6.8, 6.8)
free_y = st.floats(-2.8, 2.8)


def in_free_space(x, y):
    """Inside env_a_narrow's rooms or channel, 0.05 m off the walls."""
    if abs(x) <= 2.0:
        return abs(y) < 0.85
    return abs(x) > 2.05


@settings(max_examples=60, deadline=None, derandomize=True)
@given(free_x, free_y, free_x, free_y, st.floats(-6.5, 6.5), st.floats(-2.5, 2.5))
def test_geodesic_is_a_metric_bounded_below_by_the_straight_line(x1, y1, x2, y2, gx, gy):
    """1-Lipschitz in the start (|d(p) - d(q)| <= |p - q| + the 16-gon's slack) and >= the straight line."""
    if not (in_free_space(x1, y1) and in_free_space(x2, y2) and in_free_space(gx, gy)):
        return
    goal = np.array([[gx, gy], [gx, gy]])
    d = NARROW_GEO.distance([[x1, y1], [x2, y2]], goal)
    assert np.all(np.isfinite(d))
    assert d[0] >= np.hypot(gx - x1, gy - y1) - 1e-9
    assert abs(d[0] - d[1]) <= np.hypot(x2 - x1, y2 - y1) + 0.02


coord = st.floats(-3.0, 3.0)


@settings(max_examples=80, deadline=None, derandomize=True)
@given(st.lists(st.tuples(coord, coord, coord, coord), min_size=1, max_size=6), coord, coord, coord, coord)
def test_compiled_wall_distance_equals_the_numpy_one(walls, ax, ay, bx, by):
    w = np.asarray(walls, dtype=np.float64)
    a, b = np.array([[ax, ay]]), np.array([[bx, by]])
    np.testing.assert_allclose(min_wall_distance(a, b, w), segments_distance(a, b, w).min(axis=1), atol=1e-12)
