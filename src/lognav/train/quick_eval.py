"""The in-training test (paper: every 20 epochs, 20 test episodes): reach rate of the mean policy."""

from __future__ import annotations

import torch

from lognav.policy.actions import to_command
from lognav.sensing import ObservationBuilder
from lognav.sim import World

EVAL_SEED_BASE = 1_000_000
"""Test episodes use seeds EVAL_SEED_BASE + i, disjoint from the training streams."""


@torch.no_grad()
def reach_rate(model, scenarios: list[str], episodes: int, n_frames: int) -> float:
    """Fraction of robot-episodes that arrive without collision, over `episodes` per scenario."""
    arrived = total = 0
    for name in scenarios:
        world = World.from_scenario(name, seed=EVAL_SEED_BASE, respawn=False)
        builder = ObservationBuilder(model.method, world.n, n_frames)
        for i in range(episodes):
            world.reset(EVAL_SEED_BASE + i)
            obs = builder.reset(world.scans, world.poses, world.goals)
            while not world.done:
                mean = model.actor(torch.as_tensor(obs["frames"]), torch.as_tensor(obs["goal"])).numpy()
                world.step(to_command(mean))
                obs = builder(world.scans, world.poses, world.goals)
            arrived += int(world.arrived.sum())
            total += world.n
    return arrived / max(total, 1)
