"""ORCA baseline (pyrvo): swaps without collision, avoids obstacles and parked robots, adapter within limits."""

import numpy as np
import pytest
from conftest import make_world
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.baselines import (
    OrcaController,
    circle_polygon,
    segment_rectangle,
    static_obstacle_polygons,
    unicycle_from_velocity,
)
from lognav.eval.runner import run_episode
from lognav.sim import V_MAX, W_MAX, World


class Recording:
    """Wraps a controller and keeps every action it returned."""

    def __init__(self, inner):
        self.inner, self.name, self.privileged, self.actions = inner, inner.name, inner.privileged, []

    def reset(self, world):
        self.inner.reset(world)

    def act(self, world):
        a = self.inner.act(world)
        self.actions.append(np.array(a))
        return a


def _signed_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def test_two_robots_swap_in_free_space_without_collision():
    w = make_world([(-2, 0, 0), (2, 0, np.pi)], [(2, 0), (-2, 0)])
    ctrl = Recording(OrcaController())
    r, _ = run_episode(w, ctrl, seed=0)
    assert r.arrived.all() and not r.collided.any()
    assert r.min_separation > 0.0
    acts = np.concatenate(ctrl.actions)
    assert acts[:, 0].min() >= 0.0 and acts[:, 0].max() <= V_MAX + 1e-12
    assert np.abs(acts[:, 1]).max() <= W_MAX + 1e-12


def test_four_robot_cross_swap_without_collision():
    starts = [(-2.5, 0, 0), (2.5, 0, np.pi), (0, -2.5, np.pi / 2), (0, 2.5, -np.pi / 2)]
    goals = [(2.5, 0), (-2.5, 0), (0, 2.5), (0, -2.5)]
    r, _ = run_episode(make_world(starts, goals), OrcaController(), seed=0)
    assert r.arrived.all() and not r.collided.any()


def test_goes_around_a_static_obstacle_and_a_parked_robot():
    w = make_world([(-3, 0.3, 0)], [(3, 0)], obstacles=[{"shape": "circle", "center": [0, 0], "radius": 0.5}])
    r, _ = run_episode(w, OrcaController(), seed=0)
    assert r.arrived.all() and r.min_clearance > 0
    # robot 1 arrives at once (goal 0.1 m away) and stays as an obstacle in robot 0's way
    w = make_world([(-3, 0.3, 0), (0, 0, 0)], [(3, 0), (0.1, 0)])
    r, _ = run_episode(w, OrcaController(), seed=0)
    assert r.arrived.all() and not r.collided.any() and r.finish_step[1] == 1 and r.min_separation > 0


def test_no_static_collisions_in_the_walled_corridor():
    c = OrcaController()
    w = World.from_scenario("corridor", seed=0)
    for seed in range(2):
        r, _ = run_episode(w, c, seed)
        assert not (r.collided & (r.collision_kind == 1)).any()


@settings(max_examples=200, deadline=None)
@given(
    st.floats(-10, 10),
    st.floats(-5, 5, allow_subnormal=False),
    st.floats(-5, 5, allow_subnormal=False),
)
def test_adapter_within_the_action_limits(heading, ux, uy):
    ((v, w),) = unicycle_from_velocity([heading], [[ux, uy]])
    assert 0.0 <= v <= V_MAX and -W_MAX <= w <= W_MAX
    speed = np.hypot(ux, uy)
    assert v <= speed + 1e-12


def test_adapter_turns_towards_the_velocity_and_scales_speed_by_heading_error():
    a = unicycle_from_velocity(
        [0.0, 0.0, 0.0, 0.0, 0.0], [[0.4, 0], [0, 0.4], [-0.4, 0], [1.0, 0], [1e-5, 0]], k_w=2.0
    )
    np.testing.assert_allclose(a[0], [0.4, 0.0])  # aligned: full speed, no turn
    assert a[1, 0] == pytest.approx(0.0, abs=1e-12) and a[1, 1] == pytest.approx(W_MAX)  # 90 deg left
    assert a[2, 0] == 0.0 and abs(a[2, 1]) == pytest.approx(W_MAX)  # behind: turn on the spot
    assert a[3, 0] == V_MAX  # clipped
    np.testing.assert_array_equal(a[4], [0.0, 0.0])  # below min_speed: stop
    e = 0.3
    ((v, w),) = unicycle_from_velocity([0.0], [[0.5 * np.cos(e), 0.5 * np.sin(e)]], k_w=2.0)
    assert v == pytest.approx(0.5 * np.cos(e)) and w == pytest.approx(2.0 * e)


def test_obstacle_polygons_are_ccw_and_cover_the_geometry():
    p = circle_polygon(1.0, 2.0, 0.5, 12)
    assert _signed_area(p) > 0
    mid = (p + np.roll(p, -1, axis=0)) / 2
    assert np.hypot(mid[:, 0] - 1, mid[:, 1] - 2).min() == pytest.approx(0.5)  # circumscribes the circle
    r = segment_rectangle(0, 0, 2, 0, thickness=0.02)
    assert _signed_area(r) == pytest.approx(2.02 * 0.02)
    w = World.from_scenario("env_a_narrow", seed=0)
    polys = static_obstacle_polygons(w)
    assert len(polys) == len(w.circles) + len(w.polygons) + len(w.walls)
    assert all(_signed_area(q) > 0 for q in polys)
