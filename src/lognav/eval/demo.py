"""The scripted demo: a controller drives every robot of a scenario; writes a GIF and a trajectory PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from tqdm import tqdm

from lognav.eval.render import save_gif, save_trajectories, world_frame
from lognav.sim import World, goal_seek


def run_scripted_episode(
    scenario: str = "circle2",
    seed: int = 0,
    out_dir: str | Path = "demo",
    controller=goal_seek,
    frame_every: int = 2,
    label: str = "goal-seek",
) -> dict:
    """Run one episode to its end; write `<scenario>_<label>.gif` and `_trajectories.png` in out_dir.

    controller: `(poses (N, 3), goals (N, 2)) -> (N, 2)` (v, w). Returns outcome counts and file paths.
    """
    world = World.from_scenario(scenario, seed=seed)
    trails = [world.poses[:, :2].copy()]
    frames = [world_frame(world, trails, label)]
    with tqdm(total=world.max_steps, desc=f"{scenario} ({label})", unit="step", leave=False) as bar:
        while not world.done:
            world.step(controller(world.poses, world.goals))
            trails.append(world.poses[:, :2].copy())
            if world.step_count % frame_every == 0 or world.done:
                frames.append(world_frame(world, trails, label))
            bar.update(1)
    out_dir = Path(out_dir)
    stem = f"{world.name}_{label}"
    gif = save_gif(frames, out_dir / f"{stem}.gif", fps=int(round(1 / (world.dt * frame_every))))
    png = save_trajectories(world, np.asarray(trails), out_dir / f"{stem}_trajectories.png", label)
    return {
        "scenario": world.name,
        "seed": seed,
        "steps": world.step_count,
        "robots": world.n,
        "arrived": int(world.arrived.sum()),
        "collided": int(world.collided.sum()),
        "timed_out": int(world.timed_out.sum()),
        "gif": str(gif),
        "png": str(png),
    }
