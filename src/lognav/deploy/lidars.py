"""Simulated lidars for the sim-in-the-loop bridge and the tests: the policy's own fan and a 360-degree one.

``Lidar("policy")``: the simulator's 180-degree, 960-beam, 6 m fan (``linspace(-pi/2, pi/2, 960)``).
``Lidar("360")``: a 360-degree, 959-beam (0.375 degree), 8 m sweep starting just above -pi, like an
RPLidar on a TurtleBot. It is cast exactly with the simulator's ray caster (`lognav.sim.lidar.cast_scans`,
public API): two 180-degree fans, one facing forward and one backward, give 1918 uniform bearings
``-pi/2 + k pi/959``; every second one is kept and the sweep is rolled to start near -pi. Its front
bearings are every second bearing of the policy's fan, so its readings there equal the simulator's
(below 6 m). Both publish misses as +inf (REP 117).
"""

from __future__ import annotations

import math

import numpy as np

from lognav.sim import World
from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE
from lognav.sim.lidar import cast_scans

LIDARS = ("policy", "360")


class Lidar:
    """Scan layout and casting for one lidar kind: ``scans(world) -> (N, n)`` float32 (inf = miss)."""

    def __init__(self, kind: str):
        if kind not in LIDARS:
            raise ValueError(f"unknown lidar {kind!r}: choose one of {', '.join(LIDARS)}")
        self.kind = kind
        step = float(BEAM_ANGLES[1] - BEAM_ANGLES[0])
        if kind == "policy":
            self.n, self.angle_min, self.angle_increment, self.range_max = (
                960,
                float(BEAM_ANGLES[0]),
                step,
                6.0,
            )
        else:
            # 1918 uniform beams -pi/2 + k pi/959 (front fan k = 0..959, back fan k = 960..1917), every
            # second one kept, the sweep rolled to start just above -pi
            self.n, self.angle_increment, self.range_max = 959, 2.0 * step, 8.0
            self._k0 = 720
            self.angle_min = float(BEAM_ANGLES[0] + self._k0 * self.angle_increment - 2 * math.pi)
        self.angle_max = self.angle_min + (self.n - 1) * self.angle_increment

    def scans(self, world: World) -> np.ndarray:
        if self.kind == "policy":
            out = world.scans.astype(np.float32, copy=True)
            out[out >= MAX_RANGE] = np.inf
            return out
        geo = world.geometry()
        n = world.n
        poses = np.concatenate([world.poses, world.poses + np.array([0.0, 0.0, math.pi])])
        skip = np.concatenate([np.arange(n), np.arange(n)]).astype(np.int64)
        fans = cast_scans(
            poses, geo.circles, geo.segments, geo.discs, skip, self.range_max, None, world.walls.shape[0]
        )
        full = np.concatenate([fans[:n], fans[n:, 1:-1]], axis=1)  # (n, 1918), -pi/2 + k pi/959
        out = np.roll(full[:, ::2], -self._k0, axis=1).astype(np.float32)
        out[out >= self.range_max] = np.inf
        return out
