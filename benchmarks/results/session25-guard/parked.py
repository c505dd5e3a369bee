"""Whom the log map's robots hit, without the guard (session 25): a robot still driving, or one parked at
its goal (arrived robots stay where they are, DESIGN 3; training respawns them, so it never shows one).

    python benchmarks/results/session25-guard/parked.py models/logmap-comb1.pt cross circle1 circle2

Table II's protocol (sampled, seeds 0..49). For every robot-robot collision: is the nearest other robot
arrived (parked) or collided earlier (a wreck), or still driving? And for every orbiting timeout (came
within 1 m of its goal): is a parked robot within 1 m of its goal?
"""

from __future__ import annotations

import sys
from collections import Counter

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.sim.constants import HIT_ROBOT
from lognav.sim.world import World


def probe(policy: str, scenario: str, episodes: int = 50) -> Counter:
    ctl = make_controller(policy, deterministic=False)
    world = World.from_scenario(scenario, seed=0)
    out = Counter()
    for seed in range(episodes):
        world.reset(seed)
        ctl.reset(world)
        closest = world.goal_distances().copy()
        while not world.done:
            before_arr, before_col = world.arrived.copy(), world.collided.copy()
            world.step(ctl.act(world))
            closest = np.minimum(closest, world.goal_distances())
            new = np.flatnonzero(world.collided & ~before_col & (world.collision_kind == HIT_ROBOT))
            for i in new:
                d = np.linalg.norm(world.poses[:, :2] - world.poses[i, :2], axis=1)
                d[i] = np.inf
                j = int(np.argmin(d))
                kind = "parked" if before_arr[j] else "wreck" if before_col[j] else "driving"
                out[f"hit {kind}"] += 1
        for i in np.flatnonzero(world.timed_out):
            if closest[i] <= 1.0:
                near = np.linalg.norm(world.poses[world.arrived, :2] - world.goals[i], axis=1)
                out[
                    "near-goal timeout, parked robot within 1 m of its goal"
                    if (near < 1.0).any()
                    else "near-goal timeout, no parked robot near"
                ] += 1
        out["robot-episodes"] += world.n
    return out


if __name__ == "__main__":
    policy, *scenarios = sys.argv[1:]
    for sc in scenarios:
        print(sc, dict(sorted(probe(policy, sc).items())))
