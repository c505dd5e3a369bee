"""Figure 1 of the paper: one robot's raw scan, grid map, polar ring image and log map side by side.

`render_obs` builds the world of a scenario (``lognav.sim.World``) and draws robot ``robot``;
`render_obs_arrays` does the drawing from plain arrays (used by `render_obs` and the tests). The
nearest obstacle (the object holding the shortest reading) is circled in red in every panel, and
the titles give how many grid cells and log-map pixels it covers, so one sees a near obstacle take
more pixels in the log map than in the grid map (true within about 0.75 m; farther away the 6 m grid
is the finer one).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._conventions import BEAM_ANGLES, BLOCK, FREE, MAX_RANGE, OBSTACLE
from .gridmap import WINDOW, cell_centres, grid_map
from .logmap import log_map, pixel_points
from .scan import downsample, log_polar_rings, ring_index


def _segment_distance(points: np.ndarray, seg: np.ndarray) -> np.ndarray:
    """Distances ``(P,)`` from points ``(P, 2)`` to the segment ``(4,)`` x1, y1, x2, y2."""
    a, b = seg[:2], seg[2:]
    ab = b - a
    t = np.clip(((points - a) @ ab) / max(float(ab @ ab), 1e-18), 0.0, 1.0)
    return np.hypot(*(a + t[:, None] * ab - points).T)


def _surface_distances(points: np.ndarray, circles: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """``(P, C + S)`` distance from each point to each circle outline / segment."""
    cols = [np.abs(np.hypot(points[:, 0] - c[0], points[:, 1] - c[1]) - c[2]) for c in circles]
    cols += [_segment_distance(points, s) for s in segments]
    if not cols:
        return np.full((len(points), 0), np.inf)
    return np.stack(cols, axis=1)


SEGMENT_BAND = 0.1
"""Half-thickness (m) given to a wall segment when counting the pixels it covers."""


def nearest_obstacle(
    scan: np.ndarray,
    pose: np.ndarray | None = None,
    circles: np.ndarray | None = None,
    segments: np.ndarray | None = None,
    tol: float = 0.03,
    max_range: float = MAX_RANGE,
) -> tuple[np.ndarray, tuple[str, np.ndarray] | None]:
    """The object holding the scan's shortest reading: ``(beams, shape)``.

    ``beams`` ``(960,)`` bool marks the beams that hit it. With the world geometry (``pose``,
    ``circles`` (C, 3) x, y, r - robots and pedestrians included - and ``segments`` (S, 4)), the object
    is the primitive nearest that hit point, its beams those ending within ``tol`` m of it, and
    ``shape`` is ``("circle", (x, y, r))`` or ``("segment", (x1, y1, x2, y2))`` in the world frame.
    Without geometry, ``shape`` is None and the beams are the run of neighbours whose ranges change by
    less than 0.1 m per beam.
    """
    scan = np.asarray(scan, dtype=np.float64)
    hit = scan < max_range
    mask = np.zeros(scan.shape, dtype=bool)
    if not hit.any():
        return mask, None
    b0 = int(np.argmin(np.where(hit, scan, np.inf)))
    circles = np.zeros((0, 3)) if circles is None else np.asarray(circles, dtype=np.float64).reshape(-1, 3)
    segments = np.zeros((0, 4)) if segments is None else np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    if pose is not None and len(circles) + len(segments) > 0:
        x, y, th = np.asarray(pose, dtype=np.float64)
        ang = th + BEAM_ANGLES
        pts = np.stack([x + scan * np.cos(ang), y + scan * np.sin(ang)], axis=1)
        dist = _surface_distances(pts, circles, segments)
        owner = int(np.argmin(dist[b0]))
        if dist[b0, owner] <= tol:
            if owner < len(circles):
                shape = ("circle", circles[owner])
            else:
                shape = ("segment", segments[owner - len(circles)])
            return hit & (dist[:, owner] <= tol), shape
    mask[b0] = True
    for step in (-1, 1):
        b = b0
        while 0 <= b + step < len(scan) and hit[b + step] and abs(scan[b + step] - scan[b]) < 0.1:
            b += step
            mask[b] = True
    return mask, None


def _inside(points: np.ndarray, shape: tuple[str, np.ndarray], pose: np.ndarray) -> np.ndarray:
    """Which robot-frame ``points (..., 2)`` lie inside the world-frame ``shape`` (NaN points: no)."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    wx = pose[0] + c * points[..., 0] - s * points[..., 1]
    wy = pose[1] + s * points[..., 0] + c * points[..., 1]
    flat = np.stack([wx.ravel(), wy.ravel()], axis=1)
    kind, p = shape
    if kind == "circle":
        d = np.hypot(flat[:, 0] - p[0], flat[:, 1] - p[1]) <= p[2]
    else:
        d = _segment_distance(np.nan_to_num(flat, nan=1e9), p) <= SEGMENT_BAND
    return d.reshape(points.shape[:-1]) & ~np.isnan(points[..., 0])


def render_obs_arrays(
    scan: np.ndarray,
    out_path: str | Path,
    pose: np.ndarray | None = None,
    circles: np.ndarray | None = None,
    segments: np.ndarray | None = None,
    discs: np.ndarray | None = None,
    robot: int | None = None,
    n_robots: int | None = None,
    title: str = "",
    max_range: float = MAX_RANGE,
) -> dict:
    """Draw one robot's observations to ``out_path`` (PNG) and return what the figure shows.

    scan ``(960,)`` metres; pose ``(3,)`` world (x, y, theta); circles ``(C, 3)``, segments ``(S, 4)``,
    discs ``(M, 3)`` (robots first - ``n_robots`` of them, the drawn one ``robot`` - then pedestrians;
    drawn grey = static, cyan = robots, green = pedestrians).
    Panels: the world in the robot frame (heading up) with the rays, the raw scan (polar), the grid
    map, the polar ring image (sector x ring) and the log map. The nearest obstacle (`nearest_obstacle`)
    is circled; ``grid_cells`` / ``logmap_pixels`` count the cells / pixels that stand for points
    inside it (cell centres, `pixel_points`; walls get a 0.1 m half-thickness) and are not shown
    free - how much of each image the object takes; ``grid_marked`` / ``logmap_marked`` count the
    1.0 (obstacle) pixels its own beams set (without geometry, the covered counts are these).
    Returns ``{"out_path", "n_beams", "nearest_range", "nearest_bearing", "nearest_shape",
    "grid_cells", "logmap_pixels", "grid_marked", "logmap_marked"}``.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle

    scan = np.asarray(scan, dtype=np.float32).reshape(-1)
    pose = np.zeros(3) if pose is None else np.asarray(pose, dtype=np.float64)
    circles = np.zeros((0, 3)) if circles is None else np.asarray(circles, dtype=np.float64).reshape(-1, 3)
    segments = np.zeros((0, 4)) if segments is None else np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    discs = np.zeros((0, 3)) if discs is None else np.asarray(discs, dtype=np.float64).reshape(-1, 3)
    others = discs if robot is None else np.delete(discs, robot, axis=0)
    all_circles = np.concatenate([circles, others], axis=0)

    near, shape = nearest_obstacle(scan, pose, all_circles, segments, max_range=max_range)
    only_near = np.where(near, scan, np.float32(max_range))[None]
    grid = grid_map(scan[None])[0]
    rings = log_polar_rings(downsample(scan[None]))[0]
    lmap = log_map(scan[None])[0]
    grid_marked = grid_map(only_near)[0] == OBSTACLE
    log_marked = log_map(only_near)[0] == OBSTACLE
    if shape is not None:  # pixels standing for points inside the object, not shown free
        grid_cover = _inside(cell_centres(), shape, pose) & (grid != FREE)
        log_cover = _inside(pixel_points(max_range), shape, pose) & (lmap != FREE)
    else:
        grid_cover, log_cover = grid_marked, log_marked
    info = {
        "out_path": str(out_path),
        "n_beams": int(near.sum()),
        "nearest_range": float(scan[near].min()) if near.any() else None,
        "nearest_bearing": float(BEAM_ANGLES[near][np.argmin(scan[near])]) if near.any() else None,
        "nearest_shape": None if shape is None else shape[0],
        "grid_cells": int(grid_cover.sum()),
        "logmap_pixels": int(log_cover.sum()),
        "grid_marked": int(grid_marked.sum()),
        "logmap_marked": int(log_marked.sum()),
    }

    # robot frame -> plot: right = -y (the robot's right), up = x (ahead)
    c, s = np.cos(pose[2]), np.sin(pose[2])

    def to_plot(xy: np.ndarray) -> np.ndarray:
        d = np.asarray(xy, dtype=np.float64) - pose[:2]
        xr = c * d[..., 0] + s * d[..., 1]
        yr = -s * d[..., 0] + c * d[..., 1]
        return np.stack([-yr, xr], axis=-1)

    fig = plt.figure(figsize=(22, 4.8))
    red = dict(fill=False, edgecolor="red", linewidth=2)

    ax = fig.add_subplot(1, 5, 1)
    view = max_range + 0.5
    n_rob = len(discs) if n_robots is None else n_robots
    kinds = ["0.35"] * len(circles) + [
        "tab:cyan" if i < n_rob else "tab:green" for i in range(len(discs)) if i != robot
    ]
    for ci, colour in zip(all_circles, kinds, strict=True):
        p = to_plot(ci[:2])
        if np.hypot(*p) < view + ci[2]:
            ax.add_patch(Circle(p, ci[2], color=colour))
    for sg in segments:
        pa, pb = to_plot(sg[:2]), to_plot(sg[2:])
        ax.plot([pa[0], pb[0]], [pa[1], pb[1]], color="0.2", linewidth=2)
    ends = np.stack([-scan * np.sin(BEAM_ANGLES), scan * np.cos(BEAM_ANGLES)], axis=1)
    for b in range(0, len(scan), 12):
        ax.plot([0, ends[b, 0]], [0, ends[b, 1]], color="tab:orange", linewidth=0.4, alpha=0.6)
    hitm = scan < max_range
    ax.plot(ends[hitm, 0], ends[hitm, 1], ".", color="tab:red", markersize=1.5)
    ax.add_patch(Circle((0, 0), 0.17, color="tab:blue"))
    ax.arrow(0, 0, 0, 0.5, width=0.04, color="tab:blue")
    half = WINDOW / 2
    ax.add_patch(Rectangle((-half, -half), WINDOW, WINDOW, fill=False, linestyle="--", edgecolor="0.5"))
    if near.any():
        pn = ends[near]
        cen = pn.mean(0)
        ax.add_patch(Circle(cen, max(0.25, float(np.hypot(*(pn - cen).T).max()) + 0.15), **red))
    ax.set_xlim(-view, view)
    ax.set_ylim(-view, view)
    ax.set_aspect("equal")
    ax.set_title("world, robot frame (heading up)")

    ax = fig.add_subplot(1, 5, 2, projection="polar")
    ax.plot(BEAM_ANGLES, scan, color="tab:orange", linewidth=0.8)
    ax.plot(BEAM_ANGLES[near], scan[near], color="red", linewidth=2.5)
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(1)
    ax.set_thetamin(-90)
    ax.set_thetamax(90)
    ax.set_ylim(0, max_range)
    ax.set_title(f"(a) raw scan, {len(scan)} beams")

    def circle_pixels(ax, mask: np.ndarray, scale: float = 1.0, offset: float = 0.0) -> None:
        if mask.any():
            ii, jj = np.nonzero(mask)
            ci, cj = ii.mean(), jj.mean()
            rad = max(1.5, float(np.hypot(ii - ci, jj - cj).max()) + 1.5)
            ax.add_patch(Circle((cj * scale + offset, ci * scale + offset), rad * scale, **red))

    ax = fig.add_subplot(1, 5, 3)
    ax.imshow(grid, cmap="gray_r", vmin=0, vmax=1, interpolation="nearest")
    circle_pixels(ax, grid_cover | grid_marked)
    ax.set_title(f"(b) grid map {WINDOW:g} m: obstacle covers {info['grid_cells']} cells", fontsize=10)

    ax = fig.add_subplot(1, 5, 4)
    ax.imshow(rings[::-1], cmap="gray_r", vmin=0, vmax=1, interpolation="nearest", aspect="auto")
    if near.any():
        sec = np.nonzero(near)[0] // BLOCK
        k = ring_index(scan[near].astype(np.float64))
        keep = k < rings.shape[1]
        ax.plot(k[keep], rings.shape[0] - 1 - sec[keep], "o", mfc="none", mec="red", markersize=6)
    ax.set_xlabel("ring k (near -> far)")
    ax.set_ylabel("sector (left at top)")
    ax.set_title("polar rings (sector x ring)")

    ax = fig.add_subplot(1, 5, 5)
    ax.imshow(lmap, cmap="gray_r", vmin=0, vmax=1, interpolation="nearest")
    circle_pixels(ax, log_cover | log_marked)
    ax.set_title(f"(c) log map: obstacle covers {info['logmap_pixels']} px", fontsize=10)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    Path(out_path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_path, dpi=110)
    plt.close(fig)
    return info


def render_obs(scenario: str, seed: int = 0, robot: int = 0, out_path: str | Path = "fig1.png") -> dict:
    """Figure 1 for robot ``robot`` of scenario ``scenario`` (seed ``seed``) at its start: writes
    ``out_path`` and returns the summary of `render_obs_arrays`."""
    from lognav.sim import World

    w = World.from_scenario(scenario, seed=seed)
    scans = np.asarray(w.scans)
    poses = np.asarray(w.poses)
    if not 0 <= robot < len(poses):
        raise ValueError(f"robot {robot} out of range: scenario {scenario!r} has {len(poses)} robots")
    g = w.geometry()
    return render_obs_arrays(
        scans[robot],
        out_path,
        pose=poses[robot],
        circles=getattr(g, "circles", None),
        segments=getattr(g, "segments", None),
        discs=getattr(g, "discs", None),
        robot=robot,
        n_robots=len(poses),
        title=f"{scenario}, seed {seed}, robot {robot}",
    )
