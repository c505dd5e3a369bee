"""Where the log map's robots time out behind the guard (session 25): orbiting near the goal or stuck.

    python benchmarks/results/session25-guard/timeouts.py models/logmap-comb1.pt cross corridor circle2
    python benchmarks/results/session25-guard/timeouts.py --reach-cap models/logmap-comb1.pt cross

Without `--reach-cap` the guard is the collision check alone (how the orbits were found); with it, the
shipped guard (`reach_cap` first).

Table II's protocol (sampled actions, seeds 0..49, the guard). For every robot that times out: the closest
it came to its goal, its goal distance at the end, the path it drove in the last 10 s and whether the
guard held it back then (guarded v below the policy's v on at least half of its last 100 steps).
Classes: `orbit` (came within 1 m of the goal and drove >= 3 m in the last 10 s), `held` (the guard held it
back), `stand` (drove < 0.5 m in the last 10 s, the guard not holding), `other`.
"""

from __future__ import annotations

import sys
from collections import Counter

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.sensing import goal_features
from lognav.sim.guard import guard_commands
from lognav.sim.world import World


def classify(policy: str, scenario: str, episodes: int = 50, cap: bool = False) -> Counter:
    ctl = make_controller(policy, deterministic=False)  # the guard is applied here, to see it act
    world = World.from_scenario(scenario, seed=0)
    out = Counter()
    for seed in range(episodes):
        world.reset(seed)
        ctl.reset(world)
        n = world.n
        closest = world.goal_distances().copy()
        pos, held = [], []
        while not world.done:
            a = ctl.act(world)
            goals = goal_features(world.poses, world.goals)[:, :2] if cap else None
            g = guard_commands(world.scans, a, goals=goals)
            held.append(g[:, 0] < a[:, 0] - 1e-9)
            closest = np.minimum(closest, world.goal_distances())
            pos.append(world.poses[:, :2].copy())
            world.step(g)
        pos, held = np.asarray(pos), np.asarray(held)
        last = pos[-100:]
        recent = np.linalg.norm(np.diff(last, axis=0), axis=2).sum(axis=0)
        held_late = held[-100:].mean(axis=0) >= 0.5
        for i in np.flatnonzero(world.timed_out[:n]):
            if closest[i] <= 1.0 and recent[i] >= 3.0:
                out["orbit"] += 1
            elif held_late[i]:
                out["held"] += 1
            elif recent[i] < 0.5:
                out["stand"] += 1
            else:
                out["other"] += 1
        out["robots"] += n
    return out


if __name__ == "__main__":
    args = sys.argv[1:]
    cap = "--reach-cap" in args
    policy, *scenarios = [a for a in args if a != "--reach-cap"]
    for sc in scenarios:
        c = classify(policy, sc, cap=cap)
        n = c.pop("robots")
        t = sum(c.values())
        parts = ", ".join(f"{k} {v}" for k, v in sorted(c.items()))
        print(f"{sc}: {t} timeouts of {n} robot-episodes ({t / n:.3f}): {parts}")
