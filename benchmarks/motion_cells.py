"""How many cells of each encoding change when a robot-sized disc ahead moves towards the lidar.

A disc of radius 0.17 m (a robot) sits `distance` m ahead and 0.3 m to the left of the lidar; it moves
0.06 m (one 0.1 s step at 0.6 m/s) or 0.18 m (three steps) closer. The scan is cast by the simulator's
lidar (`cast_scans`: 960 beams over the front 180 degrees, 6 m range) and encoded as the log map, the
log-polar ring image before the warp, and the grid map; the script prints how many of each 48 x 48 image's
cells differ. It measures how visible another robot's motion is between stacked frames (docs/decisions.md,
session 7).

Usage: python benchmarks/motion_cells.py
"""

from __future__ import annotations

import numpy as np

from lognav.sensing.gridmap import grid_map
from lognav.sensing.logmap import log_map, ring_image
from lognav.sim.lidar import cast_scans


def disc_scan(distance: float, radius: float = 0.17, lateral: float = 0.3) -> np.ndarray:
    """`(1, 960)` float32 ranges (m) of the simulator's lidar at the origin, heading +x, seeing one disc
    centred at (distance, lateral) m."""
    no_circles, no_segments = np.zeros((0, 3)), np.zeros((0, 4))
    disc = np.array([[distance, lateral, radius]])
    return cast_scans(np.zeros((1, 3)), no_circles, no_segments, disc, skip_disc=np.array([-1]))


def changed_cells(distance: float, shift: float) -> dict[str, int]:
    """Cells that differ between the encodings of the disc at `distance` and at `distance - shift` (m)."""
    a, b = disc_scan(distance), disc_scan(distance - shift)
    return {
        name: int((f(a) != f(b)).sum())
        for name, f in (("log map", log_map), ("ring image", ring_image), ("grid map", grid_map))
    }


def main() -> None:
    print("| distance (m) | shift (m) | log map | ring image | grid map |")
    print("|---|---|---|---|---|")
    for distance in (0.6, 1.0, 1.5, 2.0, 3.0, 4.0):
        for shift in (0.06, 0.18):
            c = changed_cells(distance, shift)
            print(f"| {distance:.1f} | {shift:.2f} | {c['log map']} | {c['ring image']} | {c['grid map']} |")


if __name__ == "__main__":
    main()
