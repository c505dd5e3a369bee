"""What the paper group's warp (`logmappaper`) draws against the shipped log map, for one robot disc and
for Env. e's corridor with a robot coming the other way.

    python benchmarks/results/session44-paperwarp/maps.py > benchmarks/results/session44-paperwarp/maps.md

Scans are exact (each beam's first hit on walls and discs, 6 m misses). Writes `maps.png` beside itself.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lognav.sensing import logmap as lm
from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE, ROBOT_RADIUS

HERE = Path(__file__).resolve().parent
RANGES = (0.6, 1.0, 1.5, 2.0, 3.0)
BEARINGS = (0, 15, 30, 45, 60, 75, 85)


def disc_ranges(x: float, y: float, r: float = ROBOT_RADIUS) -> np.ndarray:
    """`(960,)` float64 m: each beam's distance to a disc centred at (x, y) in the robot frame (inf: none)."""
    u = np.stack([np.cos(BEAM_ANGLES), np.sin(BEAM_ANGLES)], axis=1)
    b = u @ np.array([x, y])
    disc = b * b - (x * x + y * y - r * r)
    t = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
    return np.where(t > 0, t, np.inf)


def wall_ranges(y_wall: float) -> np.ndarray:
    """`(960,)` float64 m: each beam's distance to the infinite wall y = y_wall (robot frame; inf: none)."""
    s = np.sin(BEAM_ANGLES)
    with np.errstate(divide="ignore"):
        t = y_wall / s
    return np.where(t > 0, t, np.inf)


def scan_of(*ranges: np.ndarray) -> np.ndarray:
    """`(1, 960)` float32 m: the nearest of the given beams' hits, capped at the lidar's range."""
    return np.minimum(np.min(np.stack(ranges), axis=0), MAX_RANGE).astype(np.float32)[None]


def obstacle_weight(scan: np.ndarray) -> tuple[int, float]:
    """(pixels equal to 1 in `log_map`, obstacle weight in `log_map_paper`: the sum over pixels of the
    bilinear weights that fall on obstacle cells, in pixel equivalents)."""
    rings = lm.ring_image(scan)
    nearest = int((lm.log_map(scan)[0] == 1.0).sum())
    paper = float(lm.rings_to_log_map_paper((rings == 1.0).astype(np.float32))[0].sum())
    return nearest, paper


def main() -> None:
    head = " | ".join(f"{b} deg" for b in BEARINGS)
    print("# What the two warps draw of one robot disc (0.17 m radius)\n")
    print("`python maps.py`. Cells: obstacle pixels of the shipped `log_map` / obstacle weight of")
    print("`log_map_paper` (pixel equivalents: the bilinear weights on obstacle cells, summed).\n")
    print(f"| range | {head} |\n|---|" + "---|" * len(BEARINGS))
    for d in RANGES:
        cells = []
        for b in np.deg2rad(BEARINGS):
            n, p = obstacle_weight(scan_of(disc_ranges(d * np.cos(b), d * np.sin(b))))
            cells.append(f"{n} / {p:.1f}")
        print(f"| {d} m | " + " | ".join(cells) + " |")
    corridor = scan_of(wall_ranges(0.6), wall_ranges(-0.6), disc_ranges(1.2, 0.1))
    alone = scan_of(wall_ranges(0.6), wall_ranges(-0.6))
    print("\nEnv. e's corridor (walls 0.6 m either side), a robot 1.2 m ahead and 0.1 m to the left:")
    for name, s in (("with the robot", corridor), ("walls only", alone)):
        n, p = obstacle_weight(s)
        print(f"- {name}: `log_map` {n} obstacle pixels, `log_map_paper` obstacle weight {p:.1f}")
    n0, p0 = obstacle_weight(alone)
    n1, p1 = obstacle_weight(corridor)
    print(f"- the robot's share: {n1 - n0} pixels / {p1 - p0:.1f} weight")
    draw(corridor)


def draw(scan: np.ndarray) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.6))
    panels = (
        (lm.ring_image(scan)[0], "ring image (sector x ring)"),
        (lm.log_map(scan)[0], "shipped log_map (heading up)"),
        (lm.log_map_paper(scan)[0], "log_map_paper (heading left)"),
    )
    for ax, (img, title) in zip(axes, panels, strict=True):
        ax.imshow(img, cmap="gray_r", vmin=0.0, vmax=1.0, interpolation="nearest")
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle("Env. e's corridor, a robot 1.2 m ahead (black: obstacle, grey: unknown)", fontsize=10)
    fig.tight_layout()
    fig.savefig(HERE / "maps.png", dpi=110)


if __name__ == "__main__":
    main()
