"""How many obstacle pixels does each map draw for one robot disc (0.17 m) at range d and bearing b?

    python benchmarks/results/session26-goal-turn/disc_pixels.py

The scan is exact (each beam's first hit on the disc); the maps are the shipped encoders.
"""

from __future__ import annotations

import numpy as np

from lognav.sensing import ENCODERS
from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE, ROBOT_RADIUS

RANGES = (0.6, 1.0, 1.5, 2.0, 3.0)
BEARINGS = (0, 15, 30, 45, 60, 75, 85)


def disc_scan(x: float, y: float, r: float = ROBOT_RADIUS) -> np.ndarray:
    """`(1, 960)` float32 m: the scan of a lone disc centred at (x, y) in the robot frame."""
    u = np.stack([np.cos(BEAM_ANGLES), np.sin(BEAM_ANGLES)], axis=1)
    b = u @ np.array([x, y])
    disc = b * b - (x * x + y * y - r * r)
    t = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
    return np.minimum(np.where(t > 0, t, np.inf), MAX_RANGE).astype(np.float32)[None]


def main() -> None:
    head = " | ".join(f"{b} deg" for b in BEARINGS)
    for name in ("logmap", "logmapmax", "gridmap"):
        enc = ENCODERS[name].encode
        print(f"\n{name}: obstacle pixels (value 1)\n\n| range | {head} |\n|---|" + "---|" * len(BEARINGS))
        for d in RANGES:
            a = np.deg2rad(BEARINGS)
            counts = [int((enc(disc_scan(d * np.cos(t), d * np.sin(t)))[0] == 1.0).sum()) for t in a]
            print(f"| {d} m | " + " | ".join(str(c) for c in counts) + " |")


if __name__ == "__main__":
    main()
