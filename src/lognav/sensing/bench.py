"""`lognav bench sensing`: encoder throughput (maps per second) for a batch of robots, one thread.

All encoders are timed side by side in one run on the same synthetic scans (random circular
obstacles ray-cast exactly, so the grid map does realistic work), plus the open-space scan (every
beam a miss: the grid map's longest walk) and the cv2.warpPolar reference path of the log map.
Each figure is the best of a few rounds of ``repeats`` calls; maps/s = robots / seconds per call.
"""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Callable

import cv2
import numpy as np

from ._conventions import BEAM_ANGLES, MAX_RANGE, N_BEAMS, N_RINGS
from .encoders import ObservationBuilder
from .gridmap import grid_map, grid_map_codes
from .logmap import log_map, log_map_codes, log_map_linear, log_map_paper, log_map_warppolar, rings_to_log_map
from .scan import angular, downsample, log_polar_rings, raw

LOGMAP_TARGET = 20_000
"""DESIGN section 7: log maps per second for 20 robots on one core."""


def synthetic_scans(n_robots: int, n_obstacles: int = 12, seed: int = 0) -> np.ndarray:
    """``(n_robots, 960)`` float32 scans of random circles (radius 0.1-0.6 m) around each robot."""
    rng = np.random.default_rng(seed)
    c, s = np.cos(BEAM_ANGLES), np.sin(BEAM_ANGLES)
    out = np.full((n_robots, N_BEAMS), MAX_RANGE)
    for i in range(n_robots):
        for _ in range(n_obstacles):
            r = rng.uniform(0.1, 0.6)
            dist = rng.uniform(0.4, 6.5)
            ang = rng.uniform(-np.pi / 2, np.pi / 2)
            cx, cy = dist * np.cos(ang), dist * np.sin(ang)
            b = c * cx + s * cy
            disc = b * b - (cx * cx + cy * cy - r * r)
            t = b - np.sqrt(np.maximum(disc, 0.0))
            hit = (disc > 0) & (t > 0)
            out[i] = np.where(hit, np.minimum(out[i], t), out[i])
    return np.minimum(out, MAX_RANGE).astype(np.float32)


def _time(fn: Callable[[], object], repeats: int, rounds: int = 3) -> float:
    """Best seconds per call over ``rounds`` rounds of ``repeats`` calls (after one warm-up call)."""
    fn()
    best = np.inf
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(repeats):
            fn()
        best = min(best, (time.perf_counter() - t0) / repeats)
    return best


def run(n_robots: int = 20, repeats: int = 200, as_json: bool = False, quiet: bool = False) -> dict:
    """Time every encoder for ``n_robots`` robots; print a table (or JSON) and return the figures.

    Returns ``{"n_robots", "threads", "machine", "encoders": {name: {"us_per_call", "maps_per_s"}},
    "ratios": {...}, "targets": {...}}``. ``repeats`` calls per round (the slow warpPolar path uses
    a quarter of them); with the default 200 the run takes a few seconds.
    """
    cv2.setNumThreads(1)  # one thread; the Numba kernels and NumPy ops used here are single-threaded
    scans = synthetic_scans(n_robots)
    open_scans = np.full((n_robots, N_BEAMS), MAX_RANGE, dtype=np.float32)
    rings = log_polar_rings(downsample(scans))
    poses = np.zeros((n_robots, 3))
    goals = np.ones((n_robots, 2))
    builder = ObservationBuilder("logmap", n_robots)
    builder.reset(scans, poses, goals)
    slow = max(1, repeats // 4)
    cases: dict[str, tuple[Callable[[], object], int]] = {
        "logmap": (lambda: log_map(scans), repeats),
        "logmap_codes": (lambda: log_map_codes(scans), repeats),
        "logmap_warppolar": (lambda: log_map_warppolar(log_polar_rings(downsample(scans))), slow),
        "logmaplinear": (lambda: log_map_linear(scans), repeats),  # session 31 trial (bilinear warp)
        "logmappaper": (lambda: log_map_paper(scans), repeats),  # session 44 trial (the paper code's warp)
        "warp_table_only": (lambda: rings_to_log_map(rings), repeats),
        "warppolar_only": (lambda: log_map_warppolar(rings), slow),
        "rings": (lambda: log_polar_rings(downsample(scans), N_RINGS), repeats),
        "gridmap": (lambda: grid_map(scans), repeats),
        "gridmap_codes": (lambda: grid_map_codes(scans), repeats),
        "gridmap_open": (lambda: grid_map(open_scans), repeats),
        "sensor": (lambda: raw(scans), repeats),
        "angular": (lambda: angular(scans), repeats),
        "logmap_observation": (lambda: builder(scans, poses, goals), repeats),
    }
    enc = {}
    for name, (fn, reps) in cases.items():
        t = _time(fn, reps)
        enc[name] = {"us_per_call": round(t * 1e6, 2), "maps_per_s": round(n_robots / t)}
    lm = enc["logmap"]["maps_per_s"]
    result = {
        "n_robots": n_robots,
        "threads": 1,
        "machine": f"{platform.machine()} {platform.processor() or ''}".strip() + f", {os.cpu_count()} cpus",
        "encoders": enc,
        "ratios": {
            "logmap_table_vs_warppolar": round(lm / enc["logmap_warppolar"]["maps_per_s"], 1),
            "warp_table_vs_warppolar_only": round(
                enc["warp_table_only"]["maps_per_s"] / enc["warppolar_only"]["maps_per_s"], 1
            ),
        },
        "targets": {"logmap_maps_per_s": LOGMAP_TARGET, "logmap_met": bool(lm >= LOGMAP_TARGET)},
    }
    if as_json:
        print(json.dumps(result, indent=2))
    elif not quiet:
        print(f"sensing encoders, {n_robots} robots, 1 thread ({result['machine']})")
        print(f"{'encoder':<22}{'us/call':>12}{'maps/s':>12}")
        for name, v in enc.items():
            print(f"{name:<22}{v['us_per_call']:>12.1f}{v['maps_per_s']:>12,}")
        for name, v in result["ratios"].items():
            print(f"{name}: {v}x")
        status = "met" if result["targets"]["logmap_met"] else "NOT met"
        print(f"log_map target >= {LOGMAP_TARGET:,} maps/s: {status}")
    return result
