"""Routed ORCA with a keep-right bias (needs `orca-route.patch` applied): the preferred velocity rotated
clockwise by 0 / 10 / 20 / 30 degrees, 20 episodes per setting (seeds 1000 ...).

Usage: python keepright.py SCENARIO...   (narrow in the README)
"""

import sys

import numpy as np

from lognav.baselines.orca import OrcaController, OrcaParams
from lognav.eval.runner import evaluate


class KeepRight(OrcaController):
    """ORCA whose preferred velocity is turned `deg` degrees clockwise (to the robot's right)."""

    def __init__(self, deg: float, **params):
        super().__init__(OrcaParams(**params))
        self.turn = np.deg2rad(deg)

    def preferred_velocities(self, world):
        p = super().preferred_velocities(world)
        c, s = np.cos(-self.turn), np.sin(-self.turn)
        return np.stack([c * p[:, 0] - s * p[:, 1], s * p[:, 0] + c * p[:, 1]], 1)


for sc in sys.argv[1:]:
    for deg in (0, 10, 20, 30):
        for params in ({"route": "geodesic"}, {"route": "geodesic", "time_horizon": 2.0}):
            m = evaluate(KeepRight(deg, **params), sc, episodes=20, seed=1000, progress=False).metrics
            print(
                f"{sc:12s} deg {deg:2d} {params} Ar {m['Ar']:.3f} coll {m['collision']:.3f} to {m['timeout']:.3f}"
            )
