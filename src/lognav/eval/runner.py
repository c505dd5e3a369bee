"""The episode runner: one loop for every controller (learned, ORCA, scripted), seeded case by case.

Episode i of a scenario uses seed `base + i`, so every policy meets exactly the same cases (layout,
starts, goals). `evaluate` runs K episodes, returns the records, their aggregate metrics and the first
episode's trajectories (for the paper-style trajectory figure).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from lognav.eval.metrics import EpisodeRecord, EpisodeRecorder, aggregate
from lognav.sim import World


@dataclass
class WorldSnapshot:
    """What the plots need of a world at the end of an episode (a world is reset by the next episode)."""

    name: str
    scenario: object
    n: int
    radius: float
    t: float
    circles: np.ndarray
    polygons: list
    walls: np.ndarray
    poses: np.ndarray
    goals: np.ndarray
    arrived: np.ndarray
    collided: np.ndarray
    timed_out: np.ndarray

    @classmethod
    def of(cls, world) -> WorldSnapshot:
        return cls(
            name=world.name,
            scenario=world.scenario,
            n=world.n,
            radius=world.radius,
            t=world.t,
            circles=world.circles.copy(),
            polygons=[p.copy() for p in world.polygons],
            walls=world.walls.copy(),
            poses=world.poses.copy(),
            goals=world.goals.copy(),
            arrived=world.arrived.copy(),
            collided=world.collided.copy(),
            timed_out=world.timed_out.copy(),
        )


@dataclass
class ScenarioResult:
    """K episodes of one controller on one scenario."""

    scenario: str
    controller: str
    seed: int
    records: list[EpisodeRecord]
    metrics: dict
    snapshot: WorldSnapshot | None = None
    trails: np.ndarray | None = None
    wall_s: float = 0.0
    extra: dict = field(default_factory=dict)


def run_episode(world: World, controller, seed: int, keep_trails: bool = False):
    """Reset `world` with `seed`, run `controller` to the episode's end; returns `(record, trails | None)`."""
    world.reset(seed)
    controller.reset(world)
    rec = EpisodeRecorder(keep_trails=keep_trails)
    rec.start(world)
    while not world.done:
        actions = controller.act(world)
        was_active = world.active.copy()
        world.step(actions)
        rec.step(world, was_active)
    trails = np.asarray(rec.trails) if keep_trails else None
    return rec.finish(world, seed), trails


def evaluate(
    controller,
    scenario: str | Path,
    episodes: int = 50,
    seed: int = 0,
    *,
    progress: bool | None = True,
    keep_first_trails: bool = True,
    bar: tqdm | None = None,
    world_options: dict | None = None,
) -> ScenarioResult:
    """Run `episodes` episodes (seeds `seed`, `seed + 1`, ...) of `controller` on `scenario`.

    `bar`: an outer tqdm bar to advance by one per episode (else one is made when `progress`).
    `world_options`: extra `World` arguments, e.g. `{"accel_limits": (2.0, 3.0)}` (none: Table II's worlds).
    """
    import time

    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    t0 = time.perf_counter()
    world = World.from_scenario(scenario, seed=seed, **(world_options or {}))
    own_bar = None
    if bar is None and progress:
        own_bar = bar = tqdm(total=episodes, desc=f"{world.name} ({controller.name})", unit="ep", leave=False)
    records, snapshot, trails = [], None, None
    try:
        for i in range(episodes):
            rec, tr = run_episode(world, controller, seed + i, keep_trails=keep_first_trails and i == 0)
            records.append(rec)
            if tr is not None:
                snapshot, trails = WorldSnapshot.of(world), tr
            if bar is not None:
                bar.update(1)
    finally:
        if own_bar is not None:
            own_bar.close()
    return ScenarioResult(
        scenario=world.name,
        controller=controller.name,
        seed=seed,
        records=records,
        metrics=aggregate(records),
        snapshot=snapshot,
        trails=trails,
        wall_s=time.perf_counter() - t0,
    )
