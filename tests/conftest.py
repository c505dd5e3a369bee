"""Shared test helpers: hand-built worlds from inline scenario dicts; process state reset between tests."""

import numpy as np
import pytest
import torch

from lognav.scenarios.schema import Scenario
from lognav.sim import World

# The smallest training run that exercises everything (2 short epochs, in-process workers, tiny CNN).
TINY_TRAIN = {
    "method": "logmap",
    "scenarios": [{"scenario": "cross", "worlds": 1}, {"scenario": "real_corridor", "worlds": 1}],
    "epochs": 2,
    "steps_per_epoch": 64,
    "minibatch_size": 32,
    "update_epochs": 1,
    "workers": 0,
    "threads": 1,
    "eval_every": 1,
    "eval_episodes": 1,
    "eval_scenarios": ["real_static"],
    "channels": [4, 8, 8],
}


def make_world(
    starts, goals, obstacles=(), walls=(), pedestrians=(), time_limit=30.0, bounds=(-10, -10, 10, 10), **kw
) -> World:
    """A World with fixed robots, fixed obstacles and no randomness in the layout."""
    sc = Scenario.model_validate(
        {
            "name": "handmade",
            "time_limit": time_limit,
            "bounds": list(bounds),
            "walls": [list(w) for w in walls],
            "obstacles": list(obstacles),
            "pedestrians": list(pedestrians),
            "robots": {
                "placement": "fixed",
                "starts": [list(s) for s in starts],
                "goals": [list(g) for g in goals],
                "min_goal_distance": 0.0,
                "obstacle_clearance": 0.0,
                "min_separation": 0.0,
            },
        }
    )
    return World(sc, seed=0, **kw)


@pytest.fixture
def world_factory():
    return make_world


def drive(world: World, action, steps: int):
    """Apply the same (v, w) to every robot for `steps` steps or until the episode ends."""
    act = np.tile(np.asarray(action, dtype=np.float64), (world.n, 1))
    for _ in range(steps):
        if world.done:
            break
        world.step(act)
    return world


@pytest.fixture(autouse=True)
def _denormals_back_on():
    """A Trainer sets `torch.set_flush_denormal(True)` for its process (a learner's choice); hypothesis
    refuses to draw floats while subnormals are flushed, so every test starts with them on again."""
    yield
    torch.set_flush_denormal(False)
