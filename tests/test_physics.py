"""Kinematics, collisions, arrival, tunnelling, finished robots and timeouts on hand-built worlds."""

import numpy as np
import pytest
from conftest import drive
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.sim import DT, ROBOT_RADIUS, V_MAX, W_MAX
from lognav.sim.constants import HIT_PEDESTRIAN, HIT_ROBOT, HIT_STATIC
from lognav.sim.physics import arc_step

FAR = [[50.0, 50.0]]


@settings(derandomize=True, max_examples=200, deadline=None)
@given(st.floats(-np.pi, np.pi), st.floats(0, V_MAX), st.floats(-W_MAX, W_MAX))
def test_arc_step_matches_fine_euler_integration(th, v, w):
    x, y, t = arc_step(1.0, -2.0, th, v, w, DT)
    ex, ey, et = 1.0, -2.0, th
    n = 4000
    for _ in range(n):  # midpoint rule: second order
        mid = et + w * DT / (2 * n)
        ex += v * DT / n * np.cos(mid)
        ey += v * DT / n * np.sin(mid)
        et += w * DT / n
    assert abs(x - ex) < 1e-9 and abs(y - ey) < 1e-9 and abs(t - et) < 1e-12


def test_full_turn_closes_the_circle_and_radius_is_v_over_w(world_factory):
    w = world_factory(starts=[[0, 0, 0]], goals=FAR)
    v, om = 0.5, 0.5  # radius 1 m; a full turn takes 2*pi / 0.5 s
    steps = 2 * np.pi / om / DT
    k = int(round(steps))
    assert abs(k - steps) < 0.5
    for _ in range(k):
        w.step([[v, om]])
    # after k steps the heading advanced k*w*dt; the position lies on the circle centred (0, 1) of radius 1
    assert abs(np.hypot(w.poses[0, 0], w.poses[0, 1] - 1.0) - 1.0) < 1e-9
    assert abs(w.path_length[0] - k * v * DT) < 1e-9


def test_straight_motion_when_w_is_zero(world_factory):
    w = world_factory(starts=[[0, 0, np.pi / 4]], goals=FAR)
    drive(w, [0.4, 0.0], 10)
    np.testing.assert_allclose(w.poses[0], [0.4 / np.sqrt(2), 0.4 / np.sqrt(2), np.pi / 4], atol=1e-12)


def test_actions_are_clipped_to_the_limits(world_factory):
    w = world_factory(starts=[[0, 0, 0], [0, 3, 0]], goals=[[50, 0], [50, 3]])
    w.step([[5.0, 9.0], [-1.0, -9.0]])
    np.testing.assert_allclose(w.velocities, [[V_MAX, W_MAX], [0.0, -W_MAX]])
    assert w.poses[1, 0] == 0.0 and w.poses[1, 1] == 3.0  # negative v clipped to 0: turns on the spot


def test_bad_actions_raise_clear_errors(world_factory):
    w = world_factory(starts=[[0, 0, 0]], goals=FAR)
    with pytest.raises(ValueError, match="shape"):
        w.step(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="NaN or inf for robots \\[0\\]"):
        w.step([[np.nan, 0.0]])


def test_wall_collision_is_static_and_robot_stops(world_factory):
    w = world_factory(starts=[[0, 0, 0]], goals=FAR, walls=[[1.0, -1.0, 1.0, 1.0]])
    drive(w, [V_MAX, 0.0], 100)
    assert w.collided[0] and not w.arrived[0] and w.collision_kind[0] == HIT_STATIC
    # it stopped at the first sub-step in contact: overlapping the wall by at most one sub-step (0.02 m)
    assert 1.0 - ROBOT_RADIUS < w.poses[0, 0] <= 1.0 - ROBOT_RADIUS + 0.02 + 1e-9
    x = w.poses[0, 0]
    w.step([[V_MAX, 0.0]])
    assert w.poses[0, 0] == x and w.done


@pytest.mark.parametrize(
    "shape",
    [
        {"shape": "circle", "center": [1.5, 0.0], "radius": 0.3},
        {"shape": "rectangle", "center": [1.5, 0.0], "size": [0.4, 2.0], "angle": 0.3},
        {"shape": "polygon", "vertices": [[1.3, -0.5], [1.8, 0.0], [1.3, 0.5]]},
    ],
)
def test_obstacle_shapes_collide(world_factory, shape):
    w = world_factory(starts=[[0, 0, 0]], goals=FAR, obstacles=[shape])
    drive(w, [V_MAX, 0.0], 100)
    assert w.collided[0] and w.collision_kind[0] == HIT_STATIC


def test_head_on_robots_both_collide_with_kind_robot(world_factory):
    w = world_factory(starts=[[0, 0, 0], [2, 0, np.pi]], goals=[[5, 0], [-3, 0]])
    drive(w, [V_MAX, 0.0], 100)
    assert w.collided.all() and (w.collision_kind == HIT_ROBOT).all()
    assert np.hypot(*(w.poses[0, :2] - w.poses[1, :2])) >= 2 * ROBOT_RADIUS - 2 * 0.021


def test_no_tunnelling_through_a_thin_wall_at_max_speed(world_factory):
    # zero-thickness wall, robots at max speed from many offsets and angles: none ends on the other side
    for k in range(40):
        ang = -0.6 + 1.2 * k / 39
        w = world_factory(starts=[[0.0, 0.05 * k - 1.0, ang]], goals=FAR, walls=[[0.9, -5.0, 0.9, 5.0]])
        drive(w, [V_MAX, 0.0], 200)
        assert w.collided[0] and w.poses[0, 0] < 0.9


def test_no_tunnelling_between_robots_crossing_at_max_speed(world_factory):
    w = world_factory(starts=[[-1.0, 0.0, 0.0], [0.0, -1.0, np.pi / 2]], goals=[[5, 0], [0, 5]])
    drive(w, [V_MAX, 0.0], 100)
    assert w.collided.all()


def test_pedestrian_collision_kind_and_schedule(world_factory):
    ped = {"radius": 0.3, "waypoints": [[1.0, -2.0], [1.0, 2.0]], "speed": 1.0, "appear_at": 1.0}
    w = world_factory(starts=[[0, 0, 0]], goals=FAR, pedestrians=[ped])
    assert not w.pedestrians.visible[0]
    assert w.geometry().discs.shape == (1, 3)  # absent before it appears
    drive(w, [0.0, 0.0], 15)
    assert w.pedestrians.visible[0] and w.geometry().discs.shape == (2, 3)
    np.testing.assert_allclose(w.pedestrians.discs[0, :2], [1.0, -1.5], atol=1e-9)  # 0.5 s walked
    drive(w, [V_MAX, 0.0], 100)
    assert w.collided[0] and w.collision_kind[0] == HIT_PEDESTRIAN


def test_pedestrian_stops_at_last_waypoint_or_loops(world_factory):
    stop = {"waypoints": [[0.0, 5.0], [2.0, 5.0]], "speed": 1.0}
    loop = {"waypoints": [[0.0, 8.0], [2.0, 8.0]], "speed": 1.0, "loop": True}
    w = world_factory(starts=[[0, 0, 0]], goals=FAR, pedestrians=[stop, loop])
    drive(w, [0.0, 0.0], 30)  # 3 s: the first stopped at x=2 after 2 s; the second went 2 m and back 1 m
    np.testing.assert_allclose(w.pedestrians.discs[:, :2], [[2.0, 5.0], [1.0, 8.0]], atol=1e-9)


@pytest.mark.parametrize("margin", [0.0, 0.03, 0.06])
def test_robot_margin_moves_only_the_robot_contact_distance(world_factory, margin):
    """Two robots closing head on stop where their centres first come within 0.34 m + margin (to one
    sub-step), two passing 0.38 m apart touch only past a 0.04 m margin, and a wall still counts at the
    true radius."""
    w = world_factory(starts=[[0, 0, 0], [2, 0, np.pi]], goals=[[5, 0], [-3, 0]], robot_margin=margin)
    drive(w, [V_MAX, 0.0], 100)
    assert w.collided.all() and (w.collision_kind == HIT_ROBOT).all()
    gap = w.poses[1, 0] - w.poses[0, 0]
    assert 2 * ROBOT_RADIUS + margin - 0.02 - 1e-9 <= gap < 2 * ROBOT_RADIUS + margin
    # two robots passing each other 0.38 m apart (centre to centre): contact only past a 0.04 m margin
    passing = world_factory(
        starts=[[0, 0, 0], [3, 0.38, np.pi]], goals=[[8, 0], [-5, 0.38]], robot_margin=margin
    )
    drive(passing, [V_MAX, 0.0], 60)
    assert passing.collided.all() == (margin > 0.04) and passing.collided.any() == (margin > 0.04)
    wall = world_factory(starts=[[0, 0, 0]], goals=FAR, walls=[[1.0, -1.0, 1.0, 1.0]], robot_margin=margin)
    drive(wall, [V_MAX, 0.0], 100)
    assert 1.0 - ROBOT_RADIUS < wall.poses[0, 0] <= 1.0 - ROBOT_RADIUS + 0.02 + 1e-9


@pytest.mark.parametrize("margin", [-0.01, float("nan"), 0.5])
def test_bad_robot_margin_raises(world_factory, margin):
    with pytest.raises(ValueError, match="robot_margin"):
        world_factory(starts=[[0, 0, 0]], goals=FAR, robot_margin=margin)


def test_arrival_at_tolerance_and_arrived_robot_is_an_obstacle(world_factory):
    w = world_factory(starts=[[0, 0, 0], [3.0, 0.0, np.pi]], goals=[[1.0, 0.0], [-5.0, 0.0]])
    drive(w, [V_MAX, 0.0], 100)
    assert w.arrived[0] and not w.collided[0]
    assert np.hypot(*(w.poses[0, :2] - [1.0, 0.0])) <= 0.3
    assert 0.3 - 0.021 <= np.hypot(*(w.poses[0, :2] - [1.0, 0.0]))  # stopped when it first got within 0.3
    # robot 1 drives into the robot that arrived and stays there
    assert w.collided[1] and w.collision_kind[1] == HIT_ROBOT and w.arrived[0] and not w.collided[0]


def test_timeout_flags_the_remaining_robots(world_factory):
    w = world_factory(starts=[[0, 0, 0], [0, 2, 0]], goals=[[0.5, 0.0], [50.0, 2.0]], time_limit=3.0)
    drive(w, [0.2, 0.0], 1000)
    assert w.step_count == 30 and w.done
    assert w.arrived.tolist() == [True, False] and w.timed_out.tolist() == [False, True]


def test_respawn_gives_a_new_valid_start_and_goal():
    from lognav.sim import World

    w = World.from_scenario("crowd", seed=1, respawn=True)
    drive(w, [V_MAX, 0.3], 400)
    finished = np.flatnonzero(~w.active)
    assert finished.size > 0
    old = w.goals.copy()
    got = w.respawn(finished)
    assert set(got.tolist()) <= set(finished.tolist()) and got.size > 0
    assert w.active[got].all() and not w.collided[got].any() and (w.path_length[got] == 0).all()
    assert np.all(w.goals[got] != old[got])
    assert np.all(w.layout.clearance(w.poses[got, :2]) >= ROBOT_RADIUS)
