"""`lognav render`: one episode of any controller as an animated GIF (and MP4 when ffmpeg is available)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from tqdm import tqdm

from lognav.eval.metrics import EpisodeRecorder
from lognav.eval.render import save_gif, save_mp4, save_trajectories, world_frame
from lognav.sim import World


def render_episode(
    spec_or_controller,
    scenario: str | Path,
    seed: int = 0,
    out: str | Path = "run.gif",
    rays_of: int | None = None,
    frame_every: int = 2,
    mp4: bool = True,
    progress: bool = True,
    torch_threads: int | None = 1,
) -> dict:
    """Run one episode and write `out` (GIF: robots with heading, goals, trails, optional lidar rays of
    robot `rays_of`), `<out stem>.mp4` when `mp4` and imageio-ffmpeg is installed, and
    `<out stem>_trajectories.png`. Returns outcome counts and the paths written."""
    from lognav.eval.controllers import make_controller

    ctrl = (
        make_controller(spec_or_controller, torch_threads=torch_threads)
        if isinstance(spec_or_controller, str)
        else spec_or_controller
    )
    world = World.from_scenario(scenario, seed=seed)
    if rays_of is not None and not 0 <= rays_of < world.n:
        raise ValueError(f"--rays {rays_of}: {world.name} has robots 0..{world.n - 1}")
    ctrl.reset(world)
    rec = EpisodeRecorder(keep_trails=True)
    rec.start(world)
    label = ctrl.name
    frames = [world_frame(world, rec.trails, label, rays_of)]
    with tqdm(
        total=world.max_steps, desc=f"{world.name} ({label})", unit="step", disable=not progress
    ) as bar:
        while not world.done:
            act = ctrl.act(world)
            was = world.active.copy()
            world.step(act)
            rec.step(world, was)
            if world.step_count % frame_every == 0 or world.done:
                frames.append(world_frame(world, rec.trails, label, rays_of))
            bar.update(1)
    out = Path(out)
    fps = max(1, int(round(1 / (world.dt * frame_every))))
    files = [str(save_gif(frames, out, fps=fps))]
    mp4_path = save_mp4(frames, out.with_suffix(".mp4"), fps=fps) if mp4 else None
    if mp4_path is not None:
        files.append(str(mp4_path))
    png = save_trajectories(
        world, np.asarray(rec.trails), out.with_name(out.stem + "_trajectories.png"), label
    )
    files.append(str(png))
    return {
        "scenario": world.name,
        "controller": label,
        "seed": seed,
        "steps": world.step_count,
        "robots": world.n,
        "arrived": int(world.arrived.sum()),
        "collided": int(world.collided.sum()),
        "timed_out": int(world.timed_out.sum()),
        "files": files,
        "mp4": None if mp4_path is None else str(mp4_path),
        "mp4_skipped": mp4 and mp4_path is None,
    }
