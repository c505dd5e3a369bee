"""Evaluation metrics: hand-made records and hand-driven worlds give hand-computed Ar / Aav / Atd / rates."""

import json
import math

import numpy as np
import pytest
from conftest import make_world
from hypothesis import given, settings
from hypothesis import strategies as st

from lognav.eval.metrics import (
    METRIC_KEYS,
    EpisodeRecord,
    aggregate,
    ar_standard_error,
    jsonable,
    min_pairwise_gap,
    nearest_gaps,
)
from lognav.eval.paper import env_a_pooled
from lognav.eval.runner import evaluate, run_episode
from lognav.sim.constants import HIT_PEDESTRIAN, HIT_ROBOT, HIT_STATIC, ROBOT_RADIUS


def rec(outcomes, paths, finish, w_sum, alive, sep=math.nan, clear=math.nan, dt=0.1):
    """outcomes: 'a' arrived, 's'/'r'/'p' collided with static/robot/pedestrian, 't' timed out."""
    kind = {"s": HIT_STATIC, "r": HIT_ROBOT, "p": HIT_PEDESTRIAN}
    return EpisodeRecord(
        scenario="hand",
        seed=0,
        dt=dt,
        arrived=[o == "a" for o in outcomes],
        collided=[o in kind for o in outcomes],
        collision_kind=[kind.get(o, 0) for o in outcomes],
        timed_out=[o == "t" for o in outcomes],
        path_length=paths,
        finish_step=finish,
        abs_w_sum=w_sum,
        alive_steps=alive,
        min_separation=sep,
        min_clearance=clear,
    )


def test_aggregate_of_a_mixed_hand_made_set():
    r1 = rec("ast", [2.0, 1.0, 3.0], [20, 10, 30], [1.0, 2.0, 0.0], [20, 10, 30], sep=0.1, clear=0.3)
    r2 = rec("aar", [4.0, 6.0, 0.5], [40, 60, 5], [4.0, 0.0, 0.5], [40, 60, 5], sep=-0.05, clear=0.1)
    m = aggregate([r1, r2])
    assert set(m) == set(METRIC_KEYS)
    assert m["n_robot_episodes"] == 6 and m["n_episodes"] == 2 and m["n_arrived"] == 3
    assert m["Ar"] == pytest.approx(3 / 6)
    # episodes as clusters: residuals 1 - 1.5 and 2 - 1.5, so sqrt(2 * 0.5) / 6 (the binomial gives 0.204)
    assert m["Ar_se"] == pytest.approx(1 / 6)
    assert m["n_robot_steps"] == 165
    assert m["Aav"] == pytest.approx(7.5 / 165)
    assert m["Aav_arrived"] == pytest.approx((1.0 + 4.0 + 0.0) / (20 + 40 + 60))  # the three "a" robots
    assert m["Atd"] == pytest.approx((2 + 4 + 6) / 3)  # the collided and timed-out paths do not count
    assert m["time_to_goal"] == pytest.approx((2.0 + 4.0 + 6.0) / 3)
    assert m["collision"] == pytest.approx(2 / 6)
    assert m["collision_static"] == pytest.approx(1 / 6)
    assert m["collision_robot"] == pytest.approx(1 / 6)
    assert m["collision_pedestrian"] == 0.0
    assert m["timeout"] == pytest.approx(1 / 6)
    assert m["min_separation_mean"] == pytest.approx(0.025) and m["min_separation_min"] == pytest.approx(
        -0.05
    )
    assert m["min_clearance_mean"] == pytest.approx(0.2) and m["min_clearance_min"] == pytest.approx(0.1)


episodes = st.lists(st.tuples(st.integers(1, 20), st.floats(0, 1)), min_size=2, max_size=40).map(
    lambda es: ([round(n * f) for n, f in es], [n for n, _ in es])
)


@settings(max_examples=200, deadline=None)
@given(episodes, st.randoms(use_true_random=False))
def test_ar_standard_error_ignores_episode_order_and_is_zero_for_equal_rates(eps, rnd):
    ok, n = eps
    se = ar_standard_error(ok, n)
    assert se >= 0
    order = list(range(len(ok)))
    rnd.shuffle(order)
    assert ar_standard_error([ok[i] for i in order], [n[i] for i in order]) == pytest.approx(se, abs=1e-12)
    assert ar_standard_error([2 * k for k in n], [4 * k for k in n]) == pytest.approx(0.0, abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.booleans(), min_size=2, max_size=60))
def test_ar_standard_error_with_one_robot_per_episode_is_binomial(outcomes):
    e, p = len(outcomes), sum(outcomes) / len(outcomes)
    se = ar_standard_error([int(o) for o in outcomes], [1] * e)
    assert se == pytest.approx(math.sqrt(p * (1 - p) / (e - 1)), abs=1e-12)


def test_ar_standard_error_needs_two_episodes():
    assert math.isnan(ar_standard_error([3], [4]))
    assert math.isnan(ar_standard_error([], []))


def test_rates_add_up_and_pedestrian_hits_count():
    m = aggregate([rec("pptt", [1, 1, 1, 1], [3, 4, 100, 100], [0, 0, 0, 0], [3, 4, 100, 100])])
    assert m["collision_pedestrian"] == 0.5 and m["timeout"] == 0.5 and m["Ar"] == 0.0
    assert m["Ar"] + m["collision"] + m["timeout"] == pytest.approx(1.0)


def test_no_arrival_gives_nan_atd_with_count_zero_and_null_in_json():
    m = aggregate([rec("st", [1.5, 2.5], [12, 50], [0.6, 1.0], [12, 50])])
    assert m["n_arrived"] == 0 and math.isnan(m["Atd"]) and math.isnan(m["time_to_goal"])
    assert math.isnan(m["Aav_arrived"])
    assert math.isnan(m["min_separation_mean"])  # none recorded (e.g. a one-robot world)
    j = json.loads(json.dumps(jsonable(m)))
    assert j["Atd"] is None and j["time_to_goal"] is None and j["Aav"] == pytest.approx(1.6 / 62)


def test_aggregate_needs_records():
    with pytest.raises(ValueError):
        aggregate([])


def test_nearest_gaps_by_hand():
    r = 0.17
    np.testing.assert_allclose(
        nearest_gaps([[0, 0], [3, 4], [0, 1]], r), np.array([1.0, 3.0 * 2**0.5, 1.0]) - 2 * r
    )
    assert nearest_gaps([[0, 0]], r).tolist() == [np.inf] and nearest_gaps(np.zeros((0, 2)), r).size == 0


def test_min_pairwise_gap_by_hand():
    r = ROBOT_RADIUS
    assert min_pairwise_gap([[0, 0], [3, 4], [0, 1]], r) == pytest.approx(1.0 - 2 * r)
    assert math.isnan(min_pairwise_gap([[0, 0]], r))


class Scripted:
    """Fixed per-robot actions (N, 2)."""

    name = "scripted"
    privileged = False

    def __init__(self, actions):
        self.actions = np.asarray(actions, dtype=np.float64)

    def reset(self, world):
        pass

    def act(self, world):
        return self.actions


def test_hand_driven_world_arrive_collide_timeout():
    # robot 0 drives straight 3 m to its goal (arrives at 2.7 m, the 0.3 m tolerance); robot 1 drives into a
    # wall 0.83 m ahead; robot 2 turns on the spot at 0.5 rad/s until the 10 s time limit.
    w = make_world(
        starts=[(0, 0, 0), (0, 5, 0), (0, -5, 0)],
        goals=[(3, 0), (8, 5), (8, -5)],
        walls=[(1.0, 4.0, 1.0, 6.0)],
        time_limit=10.0,
    )
    ctrl = Scripted([[0.6, 0.0], [0.6, 0.0], [0.0, 0.5]])
    r, trails = run_episode(w, ctrl, seed=0, keep_trails=True)
    assert r.arrived.tolist() == [True, False, False]
    assert r.collided.tolist() == [False, True, False] and r.collision_kind[1] == HIT_STATIC
    assert r.timed_out.tolist() == [False, False, True]
    assert r.alive_steps.tolist() == r.finish_step.tolist()
    assert r.finish_step[2] == 100 and r.steps == 100
    assert 44 <= r.finish_step[0] <= 46  # 2.7 m at 0.6 m/s = 4.5 s
    m = aggregate([r])
    assert m["Ar"] == pytest.approx(1 / 3) and m["collision_static"] == pytest.approx(1 / 3)
    assert m["timeout"] == pytest.approx(1 / 3)
    assert m["Atd"] == pytest.approx(2.7, abs=0.03)
    assert m["time_to_goal"] == pytest.approx(r.finish_step[0] * 0.1)
    assert m["Aav"] == pytest.approx(0.5 * 100 / r.finish_step.sum())
    # robots 0 and 1 drive side by side 5 m apart, robot 2 stays 5 m below robot 0's start
    assert r.min_separation == pytest.approx(5.0 - 2 * ROBOT_RADIUS, abs=1e-9)
    assert r.min_clearance == pytest.approx(0.0, abs=0.02)  # robot 1 ends touching the wall
    assert trails.shape == (101, 3, 2)
    assert trails[-1, 0, 0] == pytest.approx(r.path_length[0])


def test_same_seed_same_metrics_and_same_cases_for_every_controller():
    from lognav.eval.controllers import GoalSeekController

    a = evaluate(GoalSeekController(), "cross", episodes=2, seed=5, progress=False)
    b = evaluate(GoalSeekController(), "cross", episodes=2, seed=5, progress=False)
    assert json.dumps(jsonable(a.metrics)) == json.dumps(jsonable(b.metrics))
    assert [r.seed for r in a.records] == [5, 6]
    c = evaluate(Scripted(np.zeros((8, 2))), "cross", episodes=1, seed=5, progress=False)
    np.testing.assert_array_equal(c.trails[0], a.trails[0])  # the same starts for every controller
    np.testing.assert_array_equal(c.snapshot.goals, a.snapshot.goals)
    assert c.metrics["timeout"] == 1.0 and c.metrics["Aav"] == 0.0


def test_world_options_reach_the_evaluation_worlds():
    from lognav.eval.controllers import GoalSeekController

    free = evaluate(GoalSeekController(), "cross", episodes=1, seed=5, progress=False)
    limited = evaluate(
        GoalSeekController(),
        "cross",
        episodes=1,
        seed=5,
        progress=False,
        world_options={"accel_limits": (2.0, 3.0)},
    )
    np.testing.assert_array_equal(free.trails[0], limited.trails[0])  # the same starts
    step = np.linalg.norm(limited.trails[1] - limited.trails[0], axis=1)
    assert step.max() <= 0.2 * 0.1 + 1e-9  # v <= 2 m/s^2 x 0.1 s after the first step, from rest
    assert np.linalg.norm(free.trails[1] - free.trails[0], axis=1).max() > 0.05


def test_env_a_pooled_weights_the_halves_by_robot_episodes():
    halves = {
        "env_a_crowd": {"n_arrived": 9, "n_robot_episodes": 10, "Ar": 0.9},
        "env_a_narrow": {"n_arrived": 15, "n_robot_episodes": 30, "Ar": 0.5},
    }
    assert env_a_pooled(halves) == 24 / 40  # not the mean of the halves' Ar (0.7)
