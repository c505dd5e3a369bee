"""Dynamic obstacles (pedestrians, thrown boxes, people who block a passage) on timed waypoint paths.

Each one is a disc that appears at its `appear_at` time on its first waypoint and walks the polyline at
constant speed; it stops at the last waypoint, or walks around the closed loop when `loop` is set.
Before it appears it is absent: not seen by the lidar, not collided with.
"""

from __future__ import annotations

import numpy as np

from lognav.scenarios.schema import Pedestrian


class Pedestrians:
    """Positions of all pedestrians as a function of time; `discs` `(P, 3)`, `visible` `(P,)` bool."""

    def __init__(self, specs: list[Pedestrian]):
        self.specs = list(specs)
        self.p = len(self.specs)
        self._paths = []
        for s in self.specs:
            pts = np.asarray(s.waypoints, dtype=np.float64).reshape(-1, 2)
            if s.loop and len(pts) > 1:
                pts = np.concatenate([pts, pts[:1]])
            seg = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
            self._paths.append((pts, np.concatenate([[0.0], np.cumsum(seg)])))
        self.speeds = np.array([s.speed for s in self.specs], dtype=np.float64)
        self.discs = np.zeros((self.p, 3))
        self.discs[:, 2] = [s.radius for s in self.specs]
        self.visible = np.zeros(self.p, dtype=bool)
        self.reset()

    def reset(self) -> None:
        self.update(0.0)

    def max_step_length(self, dt: float) -> float:
        """Largest distance (m) a pedestrian covers in dt seconds."""
        return float(self.speeds.max() * dt) if self.p else 0.0

    def update(self, t: float) -> None:
        """Set `discs` and `visible` for time t (s since the episode start)."""
        if not self.p:
            return
        discs = self.discs.copy()  # new array: callers may hold the previous one
        for k, (spec, (pts, cum)) in enumerate(zip(self.specs, self._paths, strict=True)):
            tau = t - spec.appear_at
            self.visible[k] = tau >= 0.0
            s = max(tau, 0.0) * spec.speed
            total = cum[-1]
            if total <= 0.0:
                discs[k, :2] = pts[0]
                continue
            s = s % total if spec.loop else min(s, total)
            j = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(pts) - 2))
            u = (s - cum[j]) / max(cum[j + 1] - cum[j], 1e-12)
            discs[k, :2] = pts[j] + u * (pts[j + 1] - pts[j])
        self.discs = discs
        self.visible = self.visible.copy()
