"""Sensor conventions shared with the simulator (the lidar constants come from `lognav.sim.constants`).

Robot frame: x forward, y left, angles counter-clockwise positive, 0 rad = heading. Beam ``i`` of a
scan points at ``BEAM_ANGLES[i]``; beam 0 is the robot's right (-pi/2), beam 959 its left (+pi/2).
A beam that hits nothing reads exactly ``MAX_RANGE``.
"""

from __future__ import annotations

from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE, N_BEAMS

N_SECTORS = 48
"""Sectors after down-sampling (960 beams / 20), each pi/48 rad = 3.75 degrees wide."""

BLOCK = N_BEAMS // N_SECTORS
"""Beams per sector (20)."""

N_RINGS = 48
"""Log-polar rings (paper: n_s = 48)."""

MAP_SIZE = 48
"""Side of the log map and grid map images (pixels / cells)."""

FREE, OBSTACLE, UNKNOWN = 0.0, 1.0, 0.5
"""Float values of the map encoders."""

CODE_FREE, CODE_OBSTACLE, CODE_UNKNOWN = 0, 1, 2
"""uint8 codes of the same values, for compact buffers (see `to_codes` / `from_codes`)."""

__all__ = [
    "BEAM_ANGLES",
    "BLOCK",
    "CODE_FREE",
    "CODE_OBSTACLE",
    "CODE_UNKNOWN",
    "FREE",
    "MAP_SIZE",
    "MAX_RANGE",
    "N_BEAMS",
    "N_RINGS",
    "N_SECTORS",
    "OBSTACLE",
    "UNKNOWN",
]
