"""The PettingZoo ParallelEnv passes the official API test and reports outcomes per agent."""

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from lognav.envs import paper_reward, parallel_env
from lognav.envs.reward import GoalDistance
from lognav.sim import World


@pytest.mark.parametrize("scenario", ["cross", "real_pedestrians"])
def test_parallel_api_test_passes(scenario):
    env = parallel_env(scenario, seed=0)
    parallel_api_test(env, num_cycles=400)


def test_agents_leave_when_they_finish_and_outcomes_are_reported():
    env = parallel_env("corridor", seed=0)
    obs, infos = env.reset(seed=3)
    assert set(obs) == set(env.possible_agents) and obs["robot_0"]["scan"].shape == (960,)
    seen = {}
    rng = np.random.default_rng(0)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        actions = {a: np.array([0.6, rng.uniform(-0.9, 0.9)]) for a in actions}
        obs, rew, term, trunc, info = env.step(actions)
        for a in term:
            if term[a] or trunc[a]:
                assert a not in env.agents
                assert (term[a] and info[a]["outcome"] in ("arrived", "collided")) or (
                    trunc[a] and info[a]["outcome"] == "timeout"
                )
                assert not (term[a] and trunc[a])
                if info[a]["outcome"] == "collided":
                    assert info[a]["collision_kind"] in ("static", "robot", "pedestrian")
                    assert rew[a] == -500.0
                seen[a] = info[a]["outcome"]
    assert set(seen) == set(env.possible_agents)


def test_reward_is_the_papers():
    r = paper_reward(
        np.array([3.0, 3.0, 3.0, 3.0]),
        np.array([2.9, 3.1, 0.2, 1.0]),
        np.array([False, False, True, False]),
        np.array([False, False, False, True]),
    )
    np.testing.assert_allclose(r, [200 * 0.1 - 5, -200 * 0.1 - 5, 500.0, -500.0], rtol=1e-6)


def test_truncation_on_time_limit():
    env = parallel_env("cross", seed=0)
    env.reset(seed=0)
    steps = 0
    while env.agents:
        _, _, term, trunc, _ = env.step({a: np.zeros(2) for a in env.agents})
        steps += 1
    assert steps == env.world.max_steps and all(trunc.values()) and not any(term.values())


@pytest.mark.parametrize(
    "method,shape",
    [("logmap", (3, 48, 48)), ("gridmap", (3, 48, 48)), ("sensor", (3, 960)), ("angular", (3, 48))],
)
def test_encoder_observations_plug_into_the_env(method, shape):
    env = parallel_env("cross", seed=0, method=method)
    obs, _ = env.reset(seed=1)
    o = obs["robot_0"]
    assert o["frames"].shape == shape and o["frames"].dtype == np.float32 and o["goal"].shape == (3,)
    assert env.observation_space("robot_0").contains(o)
    if method == "logmap":
        parallel_api_test(env, num_cycles=100)


def test_unknown_method_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown method 'lidar2'.*logmap"):
        parallel_env("cross", method="lidar2")


def test_geodesic_goal_distance_pays_for_walking_to_the_opening():
    w = World.from_scenario("narrow", seed=0)
    w.poses[0] = [-3.0, 2.5, 0.0]  # left room, behind the wall face beside the channel (x = -2, y > 0.9)
    w.goals[0] = [3.0, 2.5]  # the same height in the right room: the straight line crosses two walls
    geo, straight = GoalDistance("geodesic"), GoalDistance("euclidean")
    d0, e0 = geo(w)[0], straight(w)[0]
    # down to the channel's corner (-2, 0.9), along it to (2, 0.9) and up again (1 cm off each corner)
    assert e0 == pytest.approx(6.0) and d0 == pytest.approx(4.0 + 2 * np.hypot(1.0, 1.6), abs=0.03)
    w.poses[0, 1] = 2.0  # 0.5 m down the wall face, towards the channel's mouth
    d1, e1 = geo(w)[0], straight(w)[0]
    assert e1 > e0 and d1 < d0  # the paper's progress term charges for the step, the geodesic one pays
    assert paper_reward([d0], [d1], [False], [False])[0] > 0 > paper_reward([e0], [e1], [False], [False])[0]


def test_geodesic_goal_distance_is_the_straight_line_in_an_open_room():
    w = World.from_scenario("crowd_walls", seed=2)  # boundary walls only: the wall pieces are obstacles
    np.testing.assert_allclose(GoalDistance("geodesic")(w), w.goal_distances())
    with pytest.raises(ValueError, match="euclidean"):
        GoalDistance("manhattan")
