"""The safety guard (`lognav.sim.guard`): exact arcs, never a contact along the kept arc, monotone in
obstacles, w untouched; and where it sits: `lognav eval --guard`, the ROS node's `~guard`."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_eval_cli import tiny_checkpoint

from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE, N_BEAMS, ROBOT_RADIUS, V_MAX, W_MAX
from lognav.sim.guard import HORIZON, MARGIN, arc_points, guard_commands, reach_cap

speeds = st.floats(0.0, V_MAX)
turns = st.floats(-W_MAX, W_MAX)
goal_coords = st.one_of(st.just(0.0), st.floats(1e-3, 3.0), st.floats(-3.0, -1e-3))


def wall_ahead(distance: float) -> np.ndarray:
    """`(960,)` scan of an infinite wall `distance` m ahead, perpendicular to the heading."""
    with np.errstate(divide="ignore"):
        r = distance / np.cos(BEAM_ANGLES)
    return np.where((r > 0) & (r < MAX_RANGE), r, MAX_RANGE)


def fine_distances(scan: np.ndarray, v: float, w: float, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """Distances (m) from the robot's centre, driving (v, w) for the guard's horizon sampled n times, to
    each return of `scan`: `(n, P)`, and the distances at the start `(P,)`."""
    hit = scan < MAX_RANGE
    px, py = scan[hit] * np.cos(BEAM_ANGLES[hit]), scan[hit] * np.sin(BEAM_ANGLES[hit])
    x, y = arc_points(v, w, np.linspace(0.0, HORIZON, n))
    return np.hypot(x[:, None] - px, y[:, None] - py), scan[hit]


@settings(max_examples=60, deadline=None, derandomize=True)
@given(speeds, turns, st.floats(0.0, 2.0))
def test_arc_points_are_the_integrated_unicycle(v, w, t_end):
    n = 4000
    dt = t_end / n
    heading = w * (np.arange(n) + 0.5) * dt  # midpoint rule on the exact heading
    x, y = arc_points(v, w, np.array([t_end]))
    assert x[0] == pytest.approx(np.sum(v * np.cos(heading) * dt), abs=1e-6)
    assert y[0] == pytest.approx(np.sum(v * np.sin(heading) * dt), abs=1e-6)


def test_free_scan_keeps_every_command():
    cmd = np.array([[0.6, 0.0], [0.3, -0.9], [0.0, 0.5], [0.45, 0.9]])
    out = guard_commands(np.full((4, N_BEAMS), MAX_RANGE), cmd)
    assert np.array_equal(out, cmd)


def test_wall_ahead_slows_to_the_fastest_level_that_stays_clear():
    clear = ROBOT_RADIUS + MARGIN
    scans = np.stack([wall_ahead(d) for d in (2.0, 0.42, 0.30, 0.20)])
    out = guard_commands(scans, np.tile([0.6, 0.0], (4, 1)))
    assert out[:, 1].tolist() == [0.0] * 4
    assert out[:, 0].tolist() == pytest.approx([0.6, 0.45, 0.15, 0.0])
    for d, v in zip((2.0, 0.42, 0.30, 0.20), out[:, 0], strict=True):
        assert v * HORIZON + clear < d or v == 0.0  # the kept straight arc ends short of the margin
    # turning on the spot is always allowed, and the turn rate is never changed
    out = guard_commands(wall_ahead(0.2)[None], [[0.6, -0.7]])
    assert out.tolist() == [[0.0, -0.7]]


def test_a_return_the_robot_moves_away_from_does_not_block():
    def scan_with(bearing_deg: float, r: float) -> np.ndarray:
        scan = np.full(N_BEAMS, MAX_RANGE)
        scan[np.abs(BEAM_ANGLES - math.radians(bearing_deg)).argmin()] = r
        return scan[None]

    beside = scan_with(-89.5, ROBOT_RADIUS + 0.5 * MARGIN)  # inside the margin, on the right
    assert guard_commands(beside, [[0.6, 0.0]]).tolist() == [[0.6, 0.0]]
    assert guard_commands(beside, [[0.6, 0.9]]).tolist() == [[0.6, 0.9]]
    ahead_right = scan_with(-45.0, 0.28)  # 0.198 m right of the straight path: clear of it
    assert guard_commands(ahead_right, [[0.6, 0.0]]).tolist() == [[0.6, 0.0]]
    assert guard_commands(ahead_right, [[0.6, -0.9]])[0, 0] < 0.6  # turning into it


scans_strategy = st.lists(
    st.tuples(st.integers(0, N_BEAMS - 1), st.floats(ROBOT_RADIUS, 1.0)), min_size=1, max_size=40
)


def scan_of(points) -> np.ndarray:
    scan = np.full(N_BEAMS, MAX_RANGE)
    for beam, r in points:
        scan[beam] = min(scan[beam], r)
    return scan


@settings(max_examples=120, deadline=None, derandomize=True)
@given(scans_strategy, speeds, turns)
def test_the_kept_arc_never_touches_a_return(points, v, w):
    """Along the whole kept arc (400 instants, not only the guard's 8) the robot's disc stays off every
    return it did not already overlap: the distance never falls below the radius, or below the start's
    distance if that was less, by more than the 1 mm the 8-instant check can miss between instants."""
    scan = scan_of(points)
    ((v_out, w_out),) = guard_commands(scan[None], [[v, w]])
    assert w_out == w and 0.0 <= v_out <= v
    assert any(v_out == pytest.approx(v * f, abs=1e-12) for f in (1.0, 0.75, 0.5, 0.25, 0.0))
    d, d0 = fine_distances(scan, v_out, w)
    assert (d >= np.minimum(ROBOT_RADIUS, d0)[None, :] - 1e-3).all()


@settings(max_examples=80, deadline=None, derandomize=True)
@given(scans_strategy, scans_strategy, speeds, turns)
def test_more_returns_never_allow_more_speed(points, more, v, w):
    scan = scan_of(points)
    denser = np.minimum(scan, scan_of(more))
    out = guard_commands(np.stack([scan, denser]), [[v, w], [v, w]])
    assert out[1, 0] <= out[0, 0]


@settings(max_examples=120, deadline=None, derandomize=True)
@given(speeds, turns, goal_coords, goal_coords)
def test_reach_cap_keeps_the_goal_outside_the_turning_circles(v, w, gx, gy):
    ((v_out, w_out),) = reach_cap([[v, w]], [[gx, gy]])
    assert w_out == w and 0.0 <= v_out <= v
    r = v_out / W_MAX  # tightest turning radius at v_out; circle centres (0, +-r)
    assert gx * gx + (abs(gy) - r) ** 2 >= r * r - 1e-9
    if gx * gx + gy * gy > 2.0 * abs(gy) * v / W_MAX + 1e-9:  # already reachable: untouched
        assert v_out == v


def test_reach_cap_turns_an_orbit_into_an_arrival():
    """Full speed and full left turn towards a goal 0.5 m to the left: the 0.67 m circle passes it 0.5 m
    off for ever; with the cap the robot slows onto a circle through the goal and arrives."""

    def closest(capped: bool) -> float:
        x, y, th, best = 0.0, 0.0, 0.0, np.inf
        for _ in range(200):
            c, s = math.cos(th), math.sin(th)
            gx, gy = c * (0.0 - x) + s * (0.5 - y), -s * (0.0 - x) + c * (0.5 - y)
            cmd = np.array([[0.6, 0.9]])
            if capped:
                cmd = reach_cap(cmd, [[gx, gy]])
            dx, dy = arc_points(cmd[0, 0], cmd[0, 1], np.array([0.1]))
            x, y, th = x + c * dx[0] - s * dy[0], y + s * dx[0] + c * dy[0], th + 0.1 * cmd[0, 1]
            best = min(best, math.hypot(x, y - 0.5))
        return best

    assert closest(False) > 0.45 and closest(True) < 0.3


def test_guard_with_goals_applies_the_reach_cap_first():
    scans = np.full((1, N_BEAMS), MAX_RANGE)
    out = guard_commands(scans, [[0.6, 0.9]], goals=[[0.0, 0.5]])
    assert out[0].tolist() == pytest.approx([0.9 * 0.25 / 1.0, 0.9])  # W_MAX d^2 / (2 |y|)
    assert guard_commands(scans, [[0.6, 0.9]]).tolist() == [[0.6, 0.9]]


def test_a_base_that_brakes_slowly_is_checked_as_it_will_run():
    """Full speed at a wall, the policy never slowing, a base that changes v by at most 0.5 m/s^2: the guard
    told the limits stops the robot before the wall; the guard that assumes an instant stop hits it."""

    def closest(aware: bool) -> float:
        x, v, best = 0.0, 0.6, np.inf
        for _ in range(40):
            kw = {"velocity": [[v, 0.0]], "accel": (0.5, 3.0)} if aware else {}
            cmd = guard_commands(wall_ahead(1.2 - x)[None], [[0.6, 0.0]], **kw)[0, 0]
            v = min(max(cmd, v - 0.05), v + 0.05)  # what the base runs: 0.5 m/s^2 over 0.1 s
            x += v * 0.1
            best = min(best, 1.2 - x)
        return best

    assert closest(True) > ROBOT_RADIUS and closest(False) < ROBOT_RADIUS
    slow = guard_commands(wall_ahead(0.6)[None], [[0.6, 0.0]], velocity=[[0.6, 0.0]], accel=(1.0, 3.0))
    assert slow[0, 0] < 0.6 == guard_commands(wall_ahead(0.6)[None], [[0.6, 0.0]])[0, 0]


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="scans"):
        guard_commands(np.full((2, 100), MAX_RANGE), [[0.1, 0.0], [0.1, 0.0]])
    with pytest.raises(ValueError, match="horizon"):
        guard_commands(np.full((1, N_BEAMS), MAX_RANGE), [[0.1, 0.0]], horizon=0.0)
    with pytest.raises(ValueError, match="goals"):
        reach_cap([[0.1, 0.0]], [[1.0, 0.0], [2.0, 0.0]])
    with pytest.raises(ValueError, match="velocity"):
        guard_commands(np.full((1, N_BEAMS), MAX_RANGE), [[0.1, 0.0]], accel=(1.0, 3.0))


def test_nav_core_guards_its_command_unless_told_not_to():
    from lognav.deploy.controller import make_controller
    from lognav.deploy.ros_node import NavCore, NodeParams

    scan = (wall_ahead(0.30), -math.pi / 2, float(BEAM_ANGLES[1] - BEAM_ANGLES[0]), 0.0, MAX_RANGE)
    out = {}
    for guard in (True, False):
        core = NavCore(make_controller("goal-seek"), NodeParams(guard=guard))  # blind to the wall
        core.on_goal(3.0, 0.0, 0.0, "odom")
        core.on_scan(*scan, t=0.0)
        core.on_odom(0.0, 0.0, 0.0, 0.0, "odom")
        out[guard] = core.tick(0.05)
    assert out[False][:2] == pytest.approx((0.6, 0.0)) and out[True][:2] == pytest.approx((0.15, 0.0))
    assert NodeParams().guard is True and NodeParams().guard_accel is None
    # told the base's limits, the node checks from the odometry's measured speed: at 0.6 m/s a slower base
    # must brake now
    core = NavCore(make_controller("goal-seek"), NodeParams(guard_accel=(1.0, 3.0)))
    core.on_goal(3.0, 0.0, 0.0, "odom")
    core.on_scan(wall_ahead(0.6), *scan[1:], t=0.0)
    core.on_odom(0.0, 0.0, 0.0, 0.0, "odom", v=0.6, w=0.0)
    assert core.tick(0.05)[0] < 0.6


def test_the_python_controller_can_guard_its_commands_too():
    from lognav.deploy.controller import make_controller

    step = float(BEAM_ANGLES[1] - BEAM_ANGLES[0])
    out = {}
    for guard in (False, True):
        ctl = make_controller("goal-seek", guard=guard)  # blind to the wall
        ctl.reset()
        out[guard] = ctl.act(wall_ahead(0.30), -math.pi / 2, step, MAX_RANGE, (3.0, 0.0))
    assert out[False] == pytest.approx((0.6, 0.0)) and out[True] == pytest.approx((0.15, 0.0))


def test_eval_guard_names_the_controller_and_refuses_scripted_ones(tmp_path):
    from lognav.eval.controllers import PolicyLoadError, make_controller
    from lognav.eval.runner import evaluate

    ckpt = tiny_checkpoint(tmp_path / "angular-test.pt")
    plain, guarded = make_controller(str(ckpt)), make_controller(str(ckpt), guard=True)
    assert guarded.name == "angular-test+guard"
    a = evaluate(plain, "crowd_walls", 2, 0, progress=False).metrics
    b = evaluate(guarded, "crowd_walls", 2, 0, progress=False).metrics
    assert a["collision_static"] > 0 and b["collision_static"] == 0.0, (a, b)
    with pytest.raises(PolicyLoadError, match="learned"):
        make_controller("orca", guard=True)


def test_reproduce_with_the_guard_labels_the_learned_rows_and_leaves_orca_alone(tmp_path, capsys):
    from lognav.eval.reproduce import reproduce

    models = tmp_path / "models"
    models.mkdir()
    tiny_checkpoint(models / "angular-comb1.pt")
    kw = dict(episodes=1, models_dir=models, progress=False, workers=1)
    plain = reproduce(out=tmp_path / "plain", **kw)["rows"]
    guarded = reproduce(out=tmp_path / "guard", guard=True, **kw)
    rows = guarded["rows"]
    assert "behind the safety guard" in guarded["markdown"]
    assert json.loads((tmp_path / "guard" / "table2.json").read_text())["guard"] is True
    ang = [r for r in rows if r["method"] == "angular map + guard" and r["n_robot_episodes"]]
    assert len(ang) == 4 and all(r["collision_static"] == 0.0 for r in ang)
    orca = [(r["scenario"], r["Ar"]) for r in rows if r["method"] == "ORCA (privileged)"]
    assert orca == [(r["scenario"], r["Ar"]) for r in plain if r["method"] == "ORCA (privileged)"]


def test_node_params_for_the_guard_parse_or_say_what_is_wrong():
    from lognav.deploy.errors import DeployError
    from lognav.deploy.ros_node import _flag, _limits

    assert [_flag(x) for x in (True, "false", "On", 0, "1")] == [True, False, True, False, True]
    assert (
        _limits("1.0 3") == [1.0, 3.0] and _limits([0.5, 2.0]) == [0.5, 2.0] and _limits("1,3") == [1.0, 3.0]
    )
    for bad, call in (("maybe", _flag), ("1.0", _limits), ([1.0, -2.0], _limits), ("a b", _limits)):
        with pytest.raises(DeployError, match="~guard"):
            call(bad)
