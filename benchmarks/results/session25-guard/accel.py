"""The guard on a base with acceleration limits (session 25): do collisions come back, and does a longer
horizon (the stopping time from full speed) remove them?

    python benchmarks/results/session25-guard/accel.py models/logmap-comb1.pt cross 20

The simulator's `accel_limits` (m/s^2, rad/s^2) bound the change of the executed command per 0.1 s step;
the guard is given the robot's goal, as in `lognav eval --guard`, and either a fixed horizon or the
robot's current (v, w) and the limits (`velocity`, `accel`). Sampled actions, seeds 0..K-1.
"""

from __future__ import annotations

import sys

from lognav.eval.controllers import make_controller
from lognav.sensing import goal_features
from lognav.sim.constants import HIT_STATIC
from lognav.sim.guard import guard_commands
from lognav.sim.world import World


def run(policy, scenario, episodes, accel, horizon, aware=False):
    ctl = make_controller(policy, deterministic=False)
    world = World.from_scenario(scenario, seed=0, accel_limits=accel)
    arr = col = static = n = 0
    for seed in range(episodes):
        world.reset(seed)
        ctl.reset(world)
        while not world.done:
            a = ctl.act(world)
            g = goal_features(world.poses, world.goals)[:, :2]
            if horizon is not None:
                known = {} if not aware or accel is None else {"velocity": world.velocities, "accel": accel}
                a = guard_commands(world.scans, a, goals=g, horizon=horizon, **known)
            world.step(a)
        arr, col, n = arr + world.arrived.sum(), col + world.collided.sum(), n + world.n
        static += (world.collision_kind == HIT_STATIC).sum()
    return arr / n, col / n, static / n


if __name__ == "__main__":
    policy, scenario, episodes = sys.argv[1], sys.argv[2], int(sys.argv[3])
    print("| linear accel limit (m/s^2) | guard | Ar | collided | of which static |")
    print("|---|---|---|---|---|")
    for a_v in (None, 1.0, 0.5):
        accel = None if a_v is None else (a_v, 3.0)
        runs = [("no guard", None, False), ("horizon 0.4 s", 0.4, False)]
        if accel is not None:
            runs += [
                (f"horizon {0.6 / a_v:.1f} s", 0.6 / a_v, False),
                ("knows v, w and the limits", 0.4, True),
            ]
        for label, h, aware in runs:
            ar, col, static = run(policy, scenario, episodes, accel, h, aware)
            print(f"| {a_v or 'none'} | {label} | {ar:.3f} | {col:.3f} | {static:.3f} |", flush=True)
