"""ORCA straight vs routed (needs `orca-route.patch` applied): Ar, collisions, timeouts per scenario.

Usage: python orca_route.py [EPISODES]   (seeds 1000 ...; 10 episodes in the README)
"""

import sys
import time

from lognav.baselines.orca import OrcaController, OrcaParams
from lognav.eval.runner import evaluate

SCENARIOS = ("narrow", "crowd_walls", "narrow_near", "env_a_narrow", "corridor", "crowd", "circle")
SCENARIOS += ("env_a_crowd", "cross")

n = int(sys.argv[1]) if len(sys.argv) > 1 else 10
for sc in SCENARIOS:
    for route in ("straight", "geodesic"):
        t = time.perf_counter()
        m = evaluate(
            OrcaController(OrcaParams(route=route)), sc, episodes=n, seed=1000, progress=False
        ).metrics
        print(
            f"{sc:14s} {route:9s} Ar {m['Ar']:.3f} coll {m['collision']:.3f} timeout {m['timeout']:.3f} "
            f"{time.perf_counter() - t:.1f}s",
            flush=True,
        )
