"""Simulator speed: steps per second of `World.step` in one process (DESIGN section 7)."""

from __future__ import annotations

import time

from lognav.sim.controllers import goal_seek
from lognav.sim.world import World


def bench_sim(scenario: str = "circle2", steps: int = 5000, seed: int = 0, warmup: int = 50) -> dict:
    """Time `steps` calls of `World.step` (all robots moved, collisions checked, all scans cast).

    Robots follow the goal-seek controller (its cost is not timed); a finished episode is reset with the
    next seed (reset time not timed either). Returns steps/s, robot-steps/s and the mean active robots.
    """
    world = World.from_scenario(scenario, seed=seed)
    for _ in range(warmup):  # compiled kernels load from the cache; warm the caches
        world.step(goal_seek(world.poses, world.goals))
    world.reset(seed)
    ep_seed = seed
    elapsed = 0.0
    active = 0
    for _ in range(steps):
        if world.done:
            ep_seed += 1
            world.reset(ep_seed)
        act = goal_seek(world.poses, world.goals)
        active += int(world.active.sum())
        t0 = time.perf_counter()
        world.step(act)
        elapsed += time.perf_counter() - t0
    return {
        "scenario": world.name,
        "robots": world.n,
        "obstacles": world.scenario.n_obstacles,
        "steps": steps,
        "seconds": elapsed,
        "steps_per_s": steps / elapsed,
        "robot_steps_per_s": steps * world.n / elapsed,
        "mean_active_robots": active / steps,
        "episodes": ep_seed - seed + 1,
    }


def format_bench(r: dict) -> str:
    return (
        f"{r['scenario']}: {r['robots']} robots, {r['obstacles']} obstacles, {r['steps']} steps over "
        f"{r['episodes']} episode(s), mean active robots {r['mean_active_robots']:.1f}\n"
        f"  {r['steps_per_s']:,.0f} steps/s   ({r['robot_steps_per_s']:,.0f} robot-steps/s, "
        f"{1e6 / r['steps_per_s']:.1f} us/step)"
    )
