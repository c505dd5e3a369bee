#!/usr/bin/env python3
"""Benchmark ``lognav.sim`` against irsim-x on the same multi-robot lidar workload.

Usage (from the repo root, with lognav's venv)::

    .venv/bin/python benchmarks/sim_vs_irsim.py [--scenario circle2] [--steps 200] [--json]

What it does, in one run:

1. Builds ``lognav.sim.World.from_scenario(scenario, seed)`` and exports its geometry (static
   circles, convex polygons, loose wall segments, pedestrian discs) and robot poses to a JSON file.
2. Creates (once) a separate venv for irsim-x (default ``benchmarks/.venv-irsim``, made with
   ``python3.11 -m venv`` + ``pip install irsim-x==1.1.4``) and runs the irsim-x half of the
   benchmark there, as a subprocess of this same file (``--_irsim-worker``), so lognav's venv
   never sees irsim-x or its dependencies.
3. Steps both simulators with the same constant action for every robot (default v=0.3 m/s,
   w=0.1 rad/s, dt from lognav or 0.1 s) and reports steps/s (one step = all robots moved,
   collisions checked, all scans cast) and the ratio lognav / irsim-x.
4. Compares scans: irsim-x casts its lidar at exactly lognav's robot poses (at step 0 and at the
   later ``--check-steps``), so the comparison isolates the ray casting from kinematics; a float64
   numpy reference caster is the tie-breaker when the two disagree. Kinematics are compared
   separately (irsim-x's own trajectory against lognav's).

How irsim-x is configured (irsim-x 1.1.4, read from its source):

* Robots: ``kinematics: diff``, ``shape: circle`` (radius from lognav, 0.17 m), one
  ``lidar2d`` sensor with ``angle_range: pi``, ``number: 960``, ``range_max: 6.0``, no noise,
  ``offset: [0, 0, 0]`` (lidar at the robot centre). irsim-x's beam angles are
  ``np.linspace(-angle_range/2, angle_range/2, number)`` relative to the heading, the same
  convention as lognav. Goals, goal threshold and velocity limits are lognav's; world
  ``collision_mode: stop`` (irsim-x's default): like lognav, a robot that collides stops and stays
  in the world; a robot that arrives is given a zero action (lognav semantics; irsim-x itself
  would let it drive on). The C++ SimWorld runs its collision check (robot/robot and
  robot/obstacle SAT on the disc's 64-gon) every step.
* Obstacles: static ``circle``, ``polygon`` (world-frame vertices) and ``linestring`` (one per
  loose segment) objects. lognav's pedestrians become static circles: at their step-0 positions
  for the timed runs (irsim-x does not move them), and moved to lognav's positions at each
  checked step for the scan check.
* Robots in the scans: ``env.step()`` runs irsim-x's C++ SimWorld, whose lidar fast path
  (``CppSim._fast_sensor_step`` -> ``SimWorld.raycast_at``) only casts against the C++
  obstacle list, which holds static and dynamic *obstacles* but never robots, so other robots
  are invisible there. The path that does see robots is the per-sensor ``Lidar2D.step`` ->
  ``_lidar_cpp.c_step`` -> ``cpp.lidar_raycast``, which gathers every other object of the env
  (robots included) each call. It is reached through the public ``robot.sensor_step()``; there
  is no YAML option for it. The benchmark's headline irsim-x figure is therefore
  ``env.step(actions)`` followed by ``robot.sensor_step()`` for every robot (which also pays for
  the discarded fast-path cast). Also timed, for context: the same with the fast-path cast
  patched out (``visible_nodup``, irsim-x's best robot-visible case), and plain ``env.step()``
  (robots invisible).

Timings: each simulator runs ``--warmup`` untimed steps (JIT), then ``--repeats`` timed runs of
``--steps`` steps, each from a fresh copy of the same episode (built outside the timed region);
the best run is reported (noise on a shared machine only slows a run down), medians are printed
too. Each step of both simulators moves every robot still going, checks collisions and casts all
N scans (finished robots keep being scanned and seen). How many robots are still going at the end
is printed for both, so the workloads can be compared.

Scan agreement seen on circle2 (seed 0): every beam within 1e-3 m; the max difference, ~1.5e-4 m,
is irsim-x's float32 arithmetic, largest on long grazing hits on discs (its ray/circle quadratic
is solved in float32 as ``b*b - 4c``); segment hits agree to ~3e-5 m. lognav matches the float64
reference to float32 output rounding (~2e-7 m). Beam angles, range cap (a miss reads range_max
in both) and lidar origin (robot centre) agree, so there is no systematic offset.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
DEFAULT_VENV = HERE / ".venv-irsim"
IRSIM_SPEC = "irsim-x==1.1.4"

ROBOT_RADIUS = 0.17
N_BEAMS = 960
FOV = math.pi
RANGE_MAX = 6.0
DT = 0.1


def log(msg: str) -> None:
    print(f"[sim_vs_irsim] {msg}", file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------------------------
# Shared helpers (used by both halves; numpy only)
# ---------------------------------------------------------------------------------------------


def polygon_edges(polygons: list[np.ndarray]) -> np.ndarray:
    """(E, 4) closed-ring edges of a list of (K, 2) vertex arrays."""
    edges = [np.concatenate([p, np.roll(p, -1, axis=0)], axis=1) for p in polygons if len(p) >= 2]
    return np.concatenate(edges, axis=0) if edges else np.zeros((0, 4))


def reference_scans(
    poses: np.ndarray,
    radii: np.ndarray,
    circles: np.ndarray,
    segments: np.ndarray,
    peds: np.ndarray,
    n_beams: int = N_BEAMS,
    fov: float = FOV,
    range_max: float = RANGE_MAX,
) -> np.ndarray:
    """Exact float64 ray cast: robot i sees static circles, pedestrians, the other robots' discs and
    all segments. A beam starting inside a disc reads 0; misses read range_max."""
    poses = np.asarray(poses, float).reshape(-1, 3)
    n = len(poses)
    rel = np.linspace(-fov / 2, fov / 2, n_beams)
    robot_discs = np.concatenate([poses[:, :2], np.asarray(radii, float).reshape(-1, 1)], axis=1)
    static_discs = np.concatenate(
        [np.asarray(circles, float).reshape(-1, 3), np.asarray(peds, float).reshape(-1, 3)], axis=0
    )
    segments = np.asarray(segments, float).reshape(-1, 4)
    out = np.full((n, n_beams), range_max)
    for i in range(n):
        ox, oy, th = poses[i]
        ang = th + rel
        dx, dy = np.cos(ang)[:, None], np.sin(ang)[:, None]
        discs = np.concatenate([static_discs, np.delete(robot_discs, i, axis=0)], axis=0)
        best = np.full(n_beams, np.inf)
        if len(discs):
            cx, cy, r = discs[:, 0] - ox, discs[:, 1] - oy, discs[:, 2]
            b = dx * cx + dy * cy  # (B, D)
            c = cx * cx + cy * cy - r * r  # (D,)
            disc = b * b - c
            with np.errstate(invalid="ignore"):
                t1 = b - np.sqrt(disc)
            t = np.where((disc >= 0) & (t1 >= 0), t1, np.inf)
            t = np.where(c <= 0, 0.0, t)  # origin inside the disc
            best = np.minimum(best, t.min(axis=1))
        if len(segments):
            ax_, ay_ = segments[:, 0] - ox, segments[:, 1] - oy
            ex, ey = segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1]
            denom = dx * ey - dy * ex  # d x e
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (ax_ * ey - ay_ * ex) / denom  # (a-o) x e / (d x e)
                u = (ax_ * dy - ay_ * dx) / denom  # (a-o) x d / (d x e)
            ok = (np.abs(denom) > 1e-12) & (t >= 0) & (u >= 0) & (u <= 1)
            best = np.minimum(best, np.where(ok, t, np.inf).min(axis=1))
        out[i] = np.minimum(best, range_max)
    return out


def scan_stats(a: np.ndarray, b: np.ndarray) -> dict:
    d = np.abs(np.asarray(a, float) - np.asarray(b, float))
    return {
        "max_abs_diff": float(d.max()) if d.size else 0.0,
        "frac_within_1e-3": float((d <= 1e-3).mean()) if d.size else 1.0,
        "frac_within_1e-2": float((d <= 1e-2).mean()) if d.size else 1.0,
        "n_beams": int(d.size),
    }


# ---------------------------------------------------------------------------------------------
# irsim-x worker (runs inside the irsim venv; must not import lognav)
# ---------------------------------------------------------------------------------------------


def _irsim_yaml(spec: dict) -> dict:
    xmin, ymin, xmax, ymax = spec["bounds"]
    dt = float(spec["dt"])
    world = {
        "height": float(ymax - ymin),
        "width": float(xmax - xmin),
        "offset": [float(xmin), float(ymin)],
        "step_time": dt,
        "sample_time": dt,
        "collision_mode": "stop",
    }
    lidar = {
        "name": "lidar2d",
        "range_min": 0.0,
        "range_max": float(spec["range_max"]),
        "angle_range": float(spec["fov"]),
        "number": int(spec["n_beams"]),
        "noise": False,
        "offset": [0.0, 0.0, 0.0],
    }
    vmax, wmax = spec["v_max"], spec["w_max"]
    robots = [
        {
            "name": f"robot_{i}",
            "number": 1,
            "kinematics": {"name": "diff"},
            "shape": {"name": "circle", "radius": float(r)},
            "state": [float(v) for v in pose],
            "goal": [float(goal[0]), float(goal[1]), 0.0],
            "goal_threshold": float(spec["goal_tolerance"]),
            "vel_min": [0.0, -float(wmax)],
            "vel_max": [float(vmax), float(wmax)],
            "sensors": [dict(lidar)],
        }
        for i, (pose, r, goal) in enumerate(zip(spec["poses"], spec["radii"], spec["goals"], strict=True))
    ]
    obstacles = []
    for i, (x, y, r) in enumerate(spec["circles"]):
        obstacles.append(
            {
                "name": f"circle_{i}",
                "number": 1,
                "shape": {"name": "circle", "radius": float(r)},
                "state": [float(x), float(y), 0.0],
            }
        )
    for i, (x, y, r) in enumerate(_ped_slots(spec, spec["pedestrians"])):
        obstacles.append(
            {
                "name": f"ped_{i}",
                "number": 1,
                "shape": {"name": "circle", "radius": float(r)},
                "state": [float(x), float(y), 0.0],
            }
        )
    for i, verts in enumerate(spec["polygons"]):
        obstacles.append(
            {
                "name": f"poly_{i}",
                "number": 1,
                "shape": {"name": "polygon", "vertices": [[float(x), float(y)] for x, y in verts]},
                "state": [0.0, 0.0, 0.0],
            }
        )
    for i, (x1, y1, x2, y2) in enumerate(spec["linestrings"]):
        obstacles.append(
            {
                "name": f"wall_{i}",
                "number": 1,
                "shape": {"name": "linestring", "vertices": [[float(x1), float(y1)], [float(x2), float(y2)]]},
                "state": [0.0, 0.0, 0.0],
            }
        )
    return {"world": world, "robot": robots, "obstacle": obstacles}


def _ped_slots(spec: dict, peds) -> list[list[float]]:
    """lognav's visible pedestrians padded to ``spec['n_ped_slots']`` discs; the spare ones are parked
    far outside the world, out of every lidar's range (irsim-x objects cannot come and go)."""
    peds = [list(map(float, p)) for p in peds]
    x0, y0 = spec["bounds"][2] + 100.0, spec["bounds"][3] + 100.0
    return peds + [[x0 + 10.0 * k, y0, 0.1] for k in range(spec["n_ped_slots"] - len(peds))]


def irsim_worker(in_path: str, out_path: str) -> None:
    import importlib.metadata as md
    import warnings

    import yaml

    warnings.filterwarnings("ignore")
    import irsim
    from irsim.world.sensors.lidar2d import Lidar2D

    spec = json.loads(Path(in_path).read_text())
    yaml_path = Path(in_path).with_suffix(".irsim.yaml")
    yaml_path.write_text(yaml.safe_dump(_irsim_yaml(spec), sort_keys=False))
    n = len(spec["poses"])
    vw = np.asarray(spec["actions"], float).reshape(n, 2)
    actions = [vw[i].reshape(2, 1) for i in range(n)]
    zeros = [np.zeros((2, 1)) for _ in range(n)]

    def make_env(patch_nodup: bool = False):
        env = irsim.make(str(yaml_path), display=False, disable_all_plot=True, log_level="ERROR", seed=0)
        robots = list(env.robot_list)
        assert len(robots) == n, (len(robots), n)
        for i, r in enumerate(robots):
            assert r.name == f"robot_{i}", r.name
            assert isinstance(r.lidar, Lidar2D)
        peds = [o for o in env.objects if str(o.name).startswith("ped_")]
        if patch_nodup:
            # env.step()'s fast-path cast is thrown away when the robot-visible cast follows; replace
            # it by the robot-visible one (irsim-x's best robot-visible case, private hook).
            def sensor_step_visible():
                for r in robots:
                    r.sensor_step()

            env._cpp._fast_sensor_step = sensor_step_visible
        return env, robots, peds

    def ranges(robots) -> np.ndarray:
        return np.stack([np.asarray(r.lidar.range_data, float).copy() for r in robots])

    def poses(robots) -> np.ndarray:
        return np.stack([np.asarray(r.state, float)[:3, 0].copy() for r in robots])

    def going(robots) -> np.ndarray:
        return np.array([not (r.stop_flag or r.arrive) for r in robots])

    def step(env, robots, mode: str) -> None:
        """One benchmark step: scripted action for robots still going (zero once arrived, as in
        lognav; collided robots are held by irsim-x's stop mode), move + collide, cast."""
        env.step([zeros[i] if r.arrive else actions[i] for i, r in enumerate(robots)])
        if mode == "visible":
            for r in robots:
                r.sensor_step()

    # --- scan check: cast the robot-visible lidar at lognav's exact poses -------------------
    env, robots, peds = make_env()
    chk_scans = []
    for snap in spec["snapshots"]:
        for r, pose in zip(robots, snap["poses"], strict=True):
            r.set_state([float(v) for v in pose])
        for o, (x, y, _r) in zip(peds, _ped_slots(spec, snap["pedestrians"]), strict=True):
            o.set_state([x, y, 0.0])
        for r in robots:
            r.sensor_step()
        chk_scans.append(ranges(robots))
    # irsim-x's default step path at step 0 (zero action so nobody moves): robots not in scans.
    env, robots, peds = make_env()
    env.step(zeros)
    default0 = ranges(robots)
    dp = poses(robots) - np.asarray(spec["poses"], float)
    dp[:, 2] = (dp[:, 2] + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(dp).max() < 1e-5, "zero action moved irsim-x robots"

    # --- irsim-x's own kinematics under the scripted actions --------------------------------
    check_steps = [int(sn["step"]) for sn in spec["snapshots"]]
    env, robots, peds = make_env()
    traj, traj_going = [], []
    for k in range(max(check_steps) + 1):
        if k in check_steps:
            traj.append(poses(robots))
            traj_going.append(going(robots))
        if k < max(check_steps):
            step(env, robots, "visible")

    # --- timing ------------------------------------------------------------------------------
    timings, going_end = {}, {}
    for mode in spec["irsim_modes"]:
        env, robots, _ = make_env(mode == "visible_nodup")
        for _ in range(int(spec["warmup"])):
            step(env, robots, mode)
        rates = []
        for _ in range(int(spec["repeats"])):
            env, robots, _ = make_env(mode == "visible_nodup")
            t0 = time.perf_counter()
            for _ in range(int(spec["steps"])):
                step(env, robots, mode)
            rates.append(int(spec["steps"]) / (time.perf_counter() - t0))
        timings[mode] = rates
        going_end[mode] = int(going(robots).sum())
        if mode != "default":  # sanity: the timed scans are the robot-visible ones
            last = ranges(robots)
            for r in robots:
                r.sensor_step()
            assert np.allclose(last, ranges(robots)), mode
    np.savez(
        out_path,
        chk_scans=np.asarray(chk_scans),
        default0=default0,
        traj=np.asarray(traj),
        traj_going=np.asarray(traj_going),
        meta=json.dumps(
            {
                "timings": timings,
                "going_end": going_end,
                "irsim_version": md.version("irsim-x"),
                "python": sys.version.split()[0],
            }
        ),
    )


# ---------------------------------------------------------------------------------------------
# Driver (lognav side)
# ---------------------------------------------------------------------------------------------


def ensure_irsim_venv(venv: Path, python: str, pkg: str) -> Path:
    py = venv / "bin" / "python"
    if not py.exists():
        log(f"creating {venv} with {python} -m venv")
        try:
            subprocess.run([python, "-m", "venv", str(venv)], check=True)
        except (OSError, subprocess.CalledProcessError) as e:
            raise SystemExit(f"could not create the irsim-x venv with '{python} -m venv': {e}") from e
    want = pkg.split("==", 1)[1] if "==" in pkg else None
    probe = subprocess.run(
        [str(py), "-c", "import importlib.metadata as m, irsim, cpp, yaml; print(m.version('irsim-x'))"],
        capture_output=True,
        text=True,
    )
    # irsim prints matplotlib-backend notes on import: the version is the last line
    have = probe.stdout.strip().splitlines()[-1] if probe.returncode == 0 and probe.stdout.strip() else None
    if have is None or (want is not None and have != want):
        log(f"pip install {pkg} into {venv} (have: {have})")
        r = subprocess.run(
            [str(py), "-m", "pip", "install", "--disable-pip-version-check", "-q", pkg],
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            sys.stderr.write(r.stdout[-4000:] + r.stderr[-4000:])
            raise SystemExit(f"pip install {pkg} failed")
    return py


def _segments_not_in_polygons(
    segments: np.ndarray, polygons: list[np.ndarray], tol: float = 1e-6
) -> np.ndarray:
    """Segments that are not an edge (either direction) of one of the polygons."""
    segments = np.asarray(segments, float).reshape(-1, 4)
    edges = polygon_edges(polygons)
    if not len(segments) or not len(edges):
        return segments
    fwd = np.abs(segments[:, None, :] - edges[None, :, :]).max(axis=2)
    rev = np.abs(segments[:, None, :] - edges[None, :, [2, 3, 0, 1]]).max(axis=2)
    matched = (np.minimum(fwd, rev) <= tol).any(axis=1)
    return segments[~matched]


def export_lognav(w) -> dict:
    """Geometry + poses of a lognav World in the worker's JSON format."""
    g = w.geometry()
    n = len(w.poses)
    discs = np.asarray(g.discs, float).reshape(-1, 3)
    polygons = [np.asarray(p, float).reshape(-1, 2) for p in (getattr(w, "polygons", None) or [])]
    segments = np.asarray(g.segments, float).reshape(-1, 4)
    loose = _segments_not_in_polygons(segments, polygons)
    walls = getattr(w, "walls", None)
    if walls is not None and len(np.asarray(walls).reshape(-1, 4)) != len(loose):
        n_walls = len(np.asarray(walls).reshape(-1, 4))
        log(f"note: {len(loose)} segments are not polygon edges, w.walls has {n_walls}")
    return {
        "poses": np.asarray(w.poses, float).tolist(),
        "radii": discs[:n, 2].tolist(),
        "circles": np.asarray(g.circles, float).reshape(-1, 3).tolist(),
        "polygons": [p.tolist() for p in polygons],
        "linestrings": loose.tolist(),
        "pedestrians": discs[n:].tolist(),
        "goals": np.asarray(w.goals, float).reshape(n, 2).tolist(),
        "goal_tolerance": float(getattr(w, "goal_tolerance", 0.3)),
        "dt": float(getattr(w, "dt", DT)),
    }


def _bounds(spec: dict, margin: float = 1.0) -> list[float]:
    pts = [np.asarray(spec["poses"], float).reshape(-1, 3)[:, :2]]
    for key in ("circles", "pedestrians"):
        c = np.asarray(spec[key], float).reshape(-1, 3)
        pts += [c[:, :2] - c[:, 2:], c[:, :2] + c[:, 2:]]
    pts += [np.asarray(p, float).reshape(-1, 2) for p in spec["polygons"]]
    s = np.asarray(spec["linestrings"], float).reshape(-1, 4)
    pts += [s[:, :2], s[:, 2:]]
    allp = np.concatenate([p for p in pts if len(p)], axis=0)
    lo, hi = allp.min(axis=0) - margin, allp.max(axis=0) + margin
    return [float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])]


def _all_segments(spec: dict) -> np.ndarray:
    polys = [np.asarray(p, float).reshape(-1, 2) for p in spec["polygons"]]
    loose = np.asarray(spec["linestrings"], float).reshape(-1, 4)
    return np.concatenate([polygon_edges(polys), loose], axis=0)


def run_lognav(args, check_steps: list[int]):
    """Export the world, record lognav's poses/scans at the check steps, then time it."""
    import lognav.sim as ls
    from lognav.sim import World

    w = World.from_scenario(args.scenario, seed=args.seed)
    spec = export_lognav(w)
    spec["v_max"], spec["w_max"] = float(ls.V_MAX), float(ls.W_MAX)
    n = len(spec["poses"])
    acts = np.tile([args.v, args.w], (n, 1)).astype(np.float64)
    snaps = []
    for k in range(max(check_steps) + 1):
        if k in check_steps:
            discs = np.asarray(w.geometry().discs, float).reshape(-1, 3)
            snaps.append(
                {
                    "step": k,
                    "poses": np.asarray(w.poses, float).tolist(),
                    "pedestrians": discs[n:].tolist(),
                    "going": np.asarray(w.active, bool).copy(),
                    "scans": np.asarray(w.scans, np.float32).copy(),
                }
            )
        if k < max(check_steps):
            w.step(acts)

    for _ in range(args.warmup):  # JIT / caches
        w.step(acts)
    rates = []
    for _ in range(args.repeats):
        w.reset(args.seed)  # the same episode again, untimed
        if not np.array_equal(np.asarray(w.poses), np.asarray(spec["poses"])):
            log("warning: World.reset(seed) did not reproduce the exported episode")
        t0 = time.perf_counter()
        for _ in range(args.steps):
            w.step(acts)
        rates.append(args.steps / (time.perf_counter() - t0))
    going_end = int(np.asarray(w.active).sum())
    if args.steps >= getattr(w, "max_steps", 10**9):
        log(f"note: --steps {args.steps} reaches lognav's episode time limit ({w.max_steps} steps)")
    return spec, snaps, rates, going_end


def run_irsim(args, spec: dict, snaps: list[dict], tmpdir: Path) -> tuple[dict, dict]:
    py = ensure_irsim_venv(Path(args.venv), args.python, args.irsim_pkg)
    wspec = dict(spec)
    wspec.update(
        n_beams=N_BEAMS,
        fov=FOV,
        range_max=RANGE_MAX,
        actions=np.tile([args.v, args.w], (len(spec["poses"]), 1)).tolist(),
        warmup=args.warmup,
        steps=args.steps,
        repeats=args.repeats,
        snapshots=[{k: s[k] for k in ("step", "poses", "pedestrians")} for s in snaps],
        n_ped_slots=max(len(s["pedestrians"]) for s in snaps),
        bounds=_bounds(spec),
        irsim_modes=args.irsim_modes,
    )
    in_path, out_path = tmpdir / "world.json", tmpdir / "irsim_out.npz"
    in_path.write_text(json.dumps(wspec))
    log(f"running irsim-x worker ({py})")
    t0 = time.perf_counter()
    env = dict(os.environ, MPLBACKEND="Agg")
    cmd = [str(py), str(Path(__file__).resolve()), "--_irsim-worker", str(in_path), str(out_path)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-6000:] + r.stderr[-6000:])
        raise SystemExit("irsim-x worker failed")
    log(f"irsim-x worker done in {time.perf_counter() - t0:.1f} s")
    out = np.load(out_path)
    res = {k: out[k] for k in out.files if k != "meta"}
    return res, json.loads(str(out["meta"]))


def _fmt_rate(rates: list[float]) -> str:
    return f"{max(rates):9.1f}   {statistics.median(rates):9.1f}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="circle2")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--steps", type=int, default=200, help="timed steps per repeat")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs per simulator; best is reported")
    ap.add_argument("--warmup", type=int, default=5, help="untimed steps first (JIT, caches)")
    ap.add_argument("--v", type=float, default=0.3, help="linear velocity of every robot, m/s")
    ap.add_argument("--w", type=float, default=0.1, help="angular velocity of every robot, rad/s")
    ap.add_argument("--check-steps", default="0,10,50", help="steps at which scans are compared")
    ap.add_argument(
        "--world-json",
        help="use this exported world instead of lognav (irsim side and "
        "reference caster only; lognav is not imported)",
    )
    ap.add_argument("--venv", default=str(DEFAULT_VENV), help="venv for irsim-x (created when missing)")
    ap.add_argument("--python", default="python3.11", help="interpreter used to create that venv")
    ap.add_argument("--irsim-pkg", default=IRSIM_SPEC, help="pip requirement for irsim-x")
    ap.add_argument(
        "--irsim-modes",
        default="visible,visible_nodup,default",
        help="irsim-x step variants to time (first = headline; 'visible' is the default)",
    )
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    ap.add_argument("--_irsim-worker", nargs=2, metavar=("IN", "OUT"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)

    if args._irsim_worker:
        irsim_worker(*args._irsim_worker)
        return 0

    args.irsim_modes = [m for m in args.irsim_modes.split(",") if m]
    check_steps = sorted({int(s) for s in args.check_steps.split(",") if s.strip()} | {0})

    lognav_rates, lognav_going_end = None, None
    with tempfile.TemporaryDirectory(prefix="sim_vs_irsim_") as td:
        tmp = Path(td)
        if args.world_json:
            spec = json.loads(Path(args.world_json).read_text())
            n = len(spec["poses"])
            spec.setdefault("radii", [ROBOT_RADIUS] * n)
            spec.setdefault("dt", DT)
            spec.setdefault("pedestrians", [])
            spec.setdefault("goals", [[1e3, 1e3]] * n)
            spec.setdefault("goal_tolerance", 0.3)
            spec.setdefault("v_max", 0.6)
            spec.setdefault("w_max", 0.9)
            check_steps = [0]
            snaps = [{"step": 0, "poses": spec["poses"], "pedestrians": spec["pedestrians"], "scans": None}]
        else:
            spec, snaps, lognav_rates, lognav_going_end = run_lognav(args, check_steps)
        res, meta = run_irsim(args, spec, snaps, tmp)

    n = len(spec["poses"])
    segs = _all_segments(spec)
    rows = []
    for j, snap in enumerate(snaps):
        ref = reference_scans(snap["poses"], spec["radii"], spec["circles"], segs, snap["pedestrians"])
        row = {"step": snap["step"], "irsim_vs_ref": scan_stats(res["chk_scans"][j], ref)}
        if snap["scans"] is not None:
            row["lognav_vs_irsim"] = scan_stats(snap["scans"], res["chk_scans"][j])
            row["lognav_vs_ref"] = scan_stats(snap["scans"], ref)
        rows.append(row)
    # beams on which the default (robot-blind) irsim-x path differs from the robot-visible one
    blind = np.abs(res["default0"] - res["chk_scans"][0]) > 1e-4
    kin = None
    if lognav_rates is not None:
        lp = np.stack([np.asarray(s["poses"], float) for s in snaps])
        d = res["traj"] - lp
        d[..., 2] = (d[..., 2] + np.pi) % (2 * np.pi) - np.pi
        kin = []
        for j, s in enumerate(snaps):  # robots still going in both (stop poses differ by design)
            both = s["going"] & res["traj_going"][j]
            dj = np.abs(d[j][both])
            kin.append(
                {
                    "step": s["step"],
                    "n_compared": int(both.sum()),
                    "going_lognav": int(s["going"].sum()),
                    "going_irsim": int(res["traj_going"][j].sum()),
                    "max_xy": float(dj[:, :2].max()) if len(dj) else 0.0,
                    "max_theta": float(dj[:, 2].max()) if len(dj) else 0.0,
                }
            )

    timings = meta["timings"]
    head = args.irsim_modes[0]
    irsim_best = max(timings[head])
    lognav_best = max(lognav_rates) if lognav_rates else None
    step0 = rows[0].get("lognav_vs_irsim")
    result = {
        "scenario": args.world_json or args.scenario,
        "steps": args.steps,
        "irsim_steps_per_s": irsim_best,
        "lognav_steps_per_s": lognav_best,
        "ratio": (lognav_best / irsim_best) if lognav_best else None,
        "scan_max_abs_diff": step0["max_abs_diff"] if step0 else None,
        "scan_frac_within_1e-3": step0["frac_within_1e-3"] if step0 else None,
        # extras
        "irsim_version": meta["irsim_version"],
        "irsim_mode": head,
        "irsim_steps_per_s_by_mode": {m: max(r) for m, r in timings.items()},
        "robots_going_at_end": {
            "lognav": lognav_going_end,
            **{f"irsim_{m}": g for m, g in meta["going_end"].items()},
        },
        "n_robots": n,
        "scan_check": rows,
        "kinematics_check": kin,
    }
    if args.json:
        print(json.dumps(result))
        return 0

    print(
        f"world {result['scenario']}: {n} robots (r={min(spec['radii']):.3g}..{max(spec['radii']):.3g} m), "
        f"{len(spec['circles'])} circles, {len(spec['polygons'])} polygons, "
        f"{len(spec['linestrings'])} loose segments, {len(spec['pedestrians'])} pedestrians; "
        f"{N_BEAMS} beams, fov 180 deg, range {RANGE_MAX} m; "
        f"action v={args.v} w={args.w} dt={spec['dt']}"
    )
    print(f"\n{'simulator':58s} {'best st/s':>9s}   {'median':>9s}")
    labels = {
        "visible": "step+sensor_step (robots seen)",
        "visible_nodup": "step, no fast cast (robots seen)",
        "default": "env.step only (robots NOT seen)",
    }
    for m in args.irsim_modes:
        print(f"{'irsim-x ' + meta['irsim_version'] + ' ' + labels.get(m, m):58s} {_fmt_rate(timings[m])}")
    if lognav_rates:
        print(f"{'lognav.sim World.step':58s} {_fmt_rate(lognav_rates)}")
        for m in args.irsim_modes:
            print(f"  ratio lognav / irsim-x[{m}]: {lognav_best / max(timings[m]):.2f}x")
    print(
        f"\nscans (irsim-x cast at lognav's poses; ref = float64 numpy caster)   [{args.steps} steps x "
        f"{args.repeats} repeats timed]"
    )
    print(f"{'step':>4s}  {'pair':16s} {'max|d| m':>10s} {'<=1e-3':>8s} {'<=1e-2':>8s}")
    for row in rows:
        for pair in ("lognav_vs_irsim", "lognav_vs_ref", "irsim_vs_ref"):
            if pair in row:
                s = row[pair]
                print(
                    f"{row['step']:4d}  {pair:16s} {s['max_abs_diff']:10.2e} {s['frac_within_1e-3']:8.4f} "
                    f"{s['frac_within_1e-2']:8.4f}"
                )
    print(
        f"irsim-x default env.step path at step 0 differs from the robot-visible cast on "
        f"{int(blind.sum())}/{blind.size} beams (the beams that hit another robot)"
    )
    if kin:
        print("kinematics, irsim-x's own trajectory vs lognav's (robots going in both):")
        for k in kin:
            print(
                f"  step {k['step']:3d}: {k['n_compared']:2d} robots compared (going: lognav "
                f"{k['going_lognav']}, irsim-x {k['going_irsim']}), max |dxy| {k['max_xy']:.1e} m, "
                f"max |dtheta| {k['max_theta']:.1e} rad"
            )
    print(
        f"robots still going after {args.steps} timed steps: "
        + ", ".join(f"{k} {v}" for k, v in result["robots_going_at_end"].items() if v is not None)
        + f" (of {n})"
    )
    if not lognav_rates:
        print("(lognav not run: --world-json given)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
