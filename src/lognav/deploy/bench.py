"""`lognav bench deploy`: batch-1 latency of `Controller.act` (and its parts) on one core.

Workload: the policy of ``--policy`` (an ``.onnx`` export) or, by default, a freshly exported untrained
log-map network of the default widths (16, 32, 64) - the latency does not depend on the weights. Input:
a 360-degree, 720-beam, 8 m scan (an RPLidar-A2-like sweep, angle_min = -pi) with inf and NaN readings,
so the resampling does real work. The process is pinned to one CPU while it measures (restored after)
and ONNX Runtime runs with one thread. Reports the median, p90 and p99 of ``act`` and of its parts:
resample (scan -> 960 beams), encode (log map + frame push), network (ONNX Runtime run).
Target (DESIGN section 7): act <= 0.5 ms.
"""

from __future__ import annotations

import json as _json
import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np

TARGET_MS = 0.5


def _scan(rng: np.random.Generator, n: int = 720) -> tuple[np.ndarray, float, float, float]:
    a = -math.pi + 2 * math.pi * np.arange(n) / n
    r = 1.5 + 2.5 * np.abs(np.sin(3 * a)) + rng.normal(0, 0.01, n)
    r[rng.random(n) < 0.05] = np.inf
    r[rng.random(n) < 0.02] = np.nan
    return r.astype(np.float32), -math.pi, 2 * math.pi / n, 8.0


def _percentiles(ts: list[float]) -> dict:
    a = np.asarray(ts) * 1e3
    return {
        "median_ms": float(np.median(a)),
        "p90_ms": float(np.percentile(a, 90)),
        "p99_ms": float(np.percentile(a, 99)),
    }


def _untrained_export(method: str, out: Path) -> Path:
    import torch

    from lognav.deploy.export import export_onnx
    from lognav.policy import ActorCritic
    from lognav.sensing import ENCODERS

    torch.manual_seed(0)
    export_onnx(ActorCritic(method, ENCODERS[method].frame_shape, 3), out)
    return out


def bench_deploy(json: bool = False, policy: str | None = None, iters: int = 2000, method: str = "logmap"):
    """Time `Controller.act`; prints a table (or one JSON object with ``json``) and returns the dict."""
    from lognav.deploy.controller import Controller
    from lognav.deploy.scan import resample

    affinity = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(policy) if policy else _untrained_export(method, Path(tmp) / f"{method}.onnx")
        ctl = Controller(path, threads=1)
        rng = np.random.default_rng(0)
        scans = [_scan(rng) for _ in range(16)]
        goal = (3.0, 1.0)
        try:
            if affinity:
                os.sched_setaffinity(0, {min(affinity)})
            ctl.reset()
            for i in range(200):  # warm up caches, the resampling table, ORT's allocator
                r, amin, inc, rmax = scans[i % 16]
                ctl.act(r, amin, inc, rmax, goal)
            t_act, t_res, t_enc, t_net = [], [], [], []
            pc = time.perf_counter
            frames, g = ctl.last_frames[None], ctl.last_goal[None]
            for i in range(iters):
                r, amin, inc, rmax = scans[i % 16]
                t0 = pc()
                ctl.act(r, amin, inc, rmax, goal)
                t1 = pc()
                s = resample(r, amin, inc, rmax)
                t2 = pc()
                ctl._push(s, goal)
                t3 = pc()
                ctl.policy.run(frames, g)
                t4 = pc()
                t_act.append(t1 - t0)
                t_res.append(t2 - t1)
                t_enc.append(t3 - t2)
                t_net.append(t4 - t3)
        finally:
            if affinity:
                os.sched_setaffinity(0, affinity)
        out = {
            "what": "Controller.act batch-1 latency, one core, ONNX Runtime 1 thread",
            "policy": str(policy) if policy else f"untrained {method} export (16, 32, 64)",
            "method": ctl.method,
            "scan": "360 deg, 720 beams, 8 m, 5% inf, 2% NaN",
            "iters": iters,
            "act": _percentiles(t_act),
            "resample": _percentiles(t_res),
            "encode": _percentiles(t_enc),
            "network": _percentiles(t_net),
            "target_ms": TARGET_MS,
            "load_avg_1min": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
            "cpus": len(affinity) if affinity else os.cpu_count(),
        }
        out["meets_target"] = out["act"]["median_ms"] <= TARGET_MS
    if json:
        print(_json.dumps(out))
    else:
        print(format_bench(out))
    return out


def format_bench(r: dict) -> str:
    lines = [
        f"{r['what']}: {r['policy']} ({r['method']}), scan {r['scan']}, {r['iters']} calls",
        f"{'part':10s} {'median ms':>10s} {'p90 ms':>8s} {'p99 ms':>8s}",
    ]
    for k in ("act", "resample", "encode", "network"):
        p = r[k]
        lines.append(f"{k:10s} {p['median_ms']:10.3f} {p['p90_ms']:8.3f} {p['p99_ms']:8.3f}")
    verdict = "meets" if r["meets_target"] else "MISSES"
    lines.append(
        f"target act <= {r['target_ms']} ms (median): {verdict}; load average {r['load_avg_1min']:.2f} "
        f"on {r['cpus']} CPUs (other processes share the core)"
    )
    return "\n".join(lines)
