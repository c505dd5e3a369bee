"""Pictures of worlds: a frame of the world, trajectory figures and animated GIFs (matplotlib, Agg).

Everything is drawn from the world's own data (`World.geometry()`, poses, goals), so what a figure shows
is what the lidar sees.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from lognav.sim import BEAM_ANGLES  # noqa: E402

_OUTCOME_COLOURS = {
    "arrived": "tab:green",
    "collided": "tab:red",
    "timeout": "tab:orange",
    "active": "tab:blue",
}


def robot_colours(n: int):
    cmap = plt.get_cmap("tab20" if n > 10 else "tab10")
    return [cmap(i % cmap.N) for i in range(n)]


def draw_static(ax, world) -> None:
    """Static obstacles and walls of `world` on `ax` (polygons filled grey, walls black)."""
    for x, y, r in world.circles:
        ax.add_patch(Circle((x, y), r, color="0.35", zorder=2))
    for poly in world.polygons:
        ax.add_patch(Polygon(poly, closed=True, color="0.35", zorder=2))
    for x1, y1, x2, y2 in world.walls:
        ax.plot([x1, x2], [y1, y2], color="k", lw=2, zorder=2)
    x0, y0, x1, y1 = world.scenario.bounds
    ax.set_xlim(x0 - 0.3, x1 + 0.3)
    ax.set_ylim(y0 - 0.3, y1 + 0.3)
    ax.set_aspect("equal")


def draw_dynamic(ax, world, trails=None, rays_of: int | None = None) -> None:
    """Robots (disc + heading), goals, pedestrians; optional trails `(T, N, 2)` and lidar rays of a robot."""
    colours = robot_colours(world.n)
    if trails is not None and len(trails) > 1:
        tr = np.asarray(trails)
        for i in range(world.n):
            ax.plot(tr[:, i, 0], tr[:, i, 1], color=colours[i], lw=1.2, alpha=0.8, zorder=3)
    if rays_of is not None:
        x, y, th = world.poses[rays_of]
        ang = th + BEAM_ANGLES[::8]
        rng = world.scans[rays_of, ::8]
        ax.plot(
            np.stack([np.full_like(ang, x), x + rng * np.cos(ang)]),
            np.stack([np.full_like(ang, y), y + rng * np.sin(ang)]),
            color="tab:cyan",
            lw=0.3,
            zorder=1,
        )
    for i in range(world.n):
        x, y, th = world.poses[i]
        gx, gy = world.goals[i]
        edge = "tab:red" if world.collided[i] else ("tab:green" if world.arrived[i] else "k")
        ax.add_patch(Circle((x, y), world.radius, facecolor=colours[i], edgecolor=edge, lw=1.5, zorder=4))
        ax.plot([x, x + 0.3 * np.cos(th)], [y, y + 0.3 * np.sin(th)], color="k", lw=1, zorder=5)
        ax.plot(gx, gy, marker="*", color=colours[i], markersize=9, markeredgecolor="k", mew=0.5, zorder=3)
    peds = world.pedestrians
    for k in np.flatnonzero(peds.visible):
        x, y, r = peds.discs[k]
        ax.add_patch(Circle((x, y), r, facecolor="tab:purple", alpha=0.7, zorder=4))


def _title(world, label: str = "") -> str:
    return (
        f"{world.name}{' - ' + label if label else ''}   t = {world.t:4.1f} s   arrived {int(world.arrived.sum())}"
        f"  collided {int(world.collided.sum())}  timeout {int(world.timed_out.sum())}  / {world.n}"
    )


def _figure(world, size: float = 6.0):
    x0, y0, x1, y1 = world.scenario.bounds
    aspect = (y1 - y0 + 0.6) / (x1 - x0 + 0.6)
    fig, ax = plt.subplots(figsize=(size, max(2.5, size * aspect) + 0.4), dpi=80)
    return fig, ax


def world_frame(world, trails=None, label: str = "", rays_of: int | None = None) -> np.ndarray:
    """`(H, W, 3)` uint8 RGB picture of the world now."""
    fig, ax = _figure(world)
    draw_static(ax, world)
    draw_dynamic(ax, world, trails, rays_of)
    ax.set_title(_title(world, label), fontsize=8)
    fig.tight_layout()
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)
    return img


def draw_trajectories(ax, world, trails) -> None:
    """Every robot's path `(T, N, 2)`, start (dot), goal (star) and outcome (edge of its final disc)."""
    trails = np.asarray(trails)
    colours = robot_colours(world.n)
    for i in range(world.n):
        ax.plot(trails[:, i, 0], trails[:, i, 1], color=colours[i], lw=1.5, zorder=3)
        ax.plot(*trails[0, i], marker="o", color=colours[i], markersize=5, zorder=4)
        ax.plot(*world.goals[i], marker="*", color=colours[i], markersize=10, markeredgecolor="k", mew=0.5)
        end = "arrived" if world.arrived[i] else "collided" if world.collided[i] else "timeout"
        ax.add_patch(
            Circle(
                tuple(world.poses[i, :2]),
                world.radius,
                facecolor="none",
                edgecolor=_OUTCOME_COLOURS[end],
                lw=1.5,
                zorder=5,
            )
        )


_LEGEND = "(circle edge: green arrived, red collided, orange timeout)"


def _savefig(fig, path: str | Path) -> Path:
    """Lay out, write (making the folder) and close `fig`; returns the path."""
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def save_trajectories(world, trails, path: str | Path, label: str = "") -> Path:
    """Trajectory figure (like the paper's Figs. 6-8): every robot's path, start, goal and outcome."""
    fig, ax = _figure(world, 7.0)
    draw_static(ax, world)
    draw_trajectories(ax, world, trails)
    ax.set_title(_title(world, label) + "\n" + _LEGEND, fontsize=8)
    return _savefig(fig, path)


def save_trajectory_panels(panels, path: str | Path, title: str = "") -> Path:
    """Side-by-side trajectory figures (like Fig. 6): `panels` = [(world, trails (T, N, 2), label), ...].

    Each world may be a `lognav.eval.runner.WorldSnapshot` (anything with the attributes plots read).
    """
    panels = list(panels)
    if not panels:
        raise ValueError("save_trajectory_panels needs at least one panel")
    x0, y0, x1, y1 = panels[0][0].scenario.bounds
    aspect = (y1 - y0 + 0.6) / (x1 - x0 + 0.6)
    k = len(panels)
    cols = min(k, 4)
    rows = (k + cols - 1) // cols
    w = 4.5 if aspect >= 0.8 else 6.0  # wide worlds (narrow, corridor) get wider panels
    fig, axes = plt.subplots(rows, cols, figsize=(w * cols, (w * aspect + 0.6) * rows), dpi=80, squeeze=False)
    for ax in axes.ravel()[k:]:
        ax.axis("off")
    for ax, (world, trails, label) in zip(axes.ravel(), panels, strict=False):
        draw_static(ax, world)
        draw_trajectories(ax, world, trails)
        ax.set_title(
            f"{label}: arrived {int(world.arrived.sum())}, collided {int(world.collided.sum())}, "
            f"timeout {int(world.timed_out.sum())} / {world.n}",
            fontsize=8,
        )
    fig.suptitle((title + "\n" if title else "") + _LEGEND, fontsize=8)
    return _savefig(fig, path)


def save_gif(frames: list[np.ndarray], path: str | Path, fps: int = 10) -> Path:
    """Write RGB frames `(H, W, 3)` uint8 as an animated GIF that loops."""
    import imageio.v2 as imageio

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    imageio.mimsave(path, frames, duration=1.0 / fps, loop=0)
    return path


def save_mp4(frames: list[np.ndarray], path: str | Path, fps: int = 10) -> Path | None:
    """Write RGB frames as an MP4 when imageio's ffmpeg plugin (`imageio-ffmpeg`) is installed, else None."""
    try:
        import imageio.v2 as imageio
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        return None
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    h = max(f.shape[0] for f in frames)
    w = max(f.shape[1] for f in frames)
    h, w = h + h % 2, w + w % 2  # even sizes for yuv420p
    padded = [
        np.pad(f, ((0, h - f.shape[0]), (0, w - f.shape[1]), (0, 0)), constant_values=255) for f in frames
    ]
    imageio.mimsave(path, padded, fps=fps, macro_block_size=1)
    return path
