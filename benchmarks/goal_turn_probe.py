"""Can a policy reach a goal that lies beside it? (session 26; the goal-circling lead of session 25)

    python benchmarks/goal_turn_probe.py models/logmap-comb1.pt models/sensor-comb1.pt
    python benchmarks/goal_turn_probe.py --sampled --episodes 4 models/*-comb1.pt

One world, no obstacles, robots 9 m apart (beyond the 6 m lidar range: each drives alone). Each robot
starts with its goal at distance d in {0.5, 0.7, 0.9, 1.2} m and bearing b in {+-45, +-90, +-135} degrees
in its own frame: 24 cases, 20 s each. At full speed a robot turns on a circle of radius
V_MAX / W_MAX = 0.67 m, so a goal beside it at d <= 1.0 m is inside that circle for some bearings and can
only be reached by slowing down. Prints the arrive rate per distance and bearing and the share of robots
that drove past 3 m without arriving ("orbit"). `--sampled` draws actions as Table II does, seeded;
`--guard` puts the safety guard (its reach cap) behind each learned policy.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.eval.runner import run_episode
from lognav.scenarios.schema import Scenario
from lognav.sim.constants import GOAL_TOLERANCE
from lognav.sim.world import World

DISTANCES = (0.5, 0.7, 0.9, 1.2)
BEARINGS_DEG = (45, 90, 135, -45, -90, -135)
SPACING = 9.0


def probe_scenario(heading: float = 0.0) -> tuple[Scenario, list[tuple[float, int]]]:
    """`(scenario, cases)`: `len(DISTANCES) * len(BEARINGS_DEG)` robots on a 9 m grid, all facing `heading`
    (rad), robot k with its goal at `cases[k] = (d m, b degrees)` in its own frame."""
    starts, goals = [], []
    cases = [(d, b) for d in DISTANCES for b in BEARINGS_DEG]
    cols = 6
    for k, (d, b) in enumerate(cases):
        x, y = (k % cols) * SPACING, (k // cols) * SPACING
        a = heading + np.deg2rad(b)
        starts.append((x, y, heading))
        goals.append((x + d * np.cos(a), y + d * np.sin(a)))
    rows = (len(cases) + cols - 1) // cols
    return Scenario.model_validate(
        {
            "name": "goal_turn_probe",
            "time_limit": 20.0,
            "bounds": [-3.0, -3.0, (cols - 1) * SPACING + 3.0, (rows - 1) * SPACING + 3.0],
            "robots": {"placement": "fixed", "starts": starts, "goals": goals, "min_goal_distance": 0.0},
        }
    ), cases


def run(policy: str, sampled: bool, episodes: int, guard: bool = False) -> dict:
    ctl = make_controller(policy, deterministic=not sampled, guard=guard)
    arrived, orbit, times = [], [], []
    for ep in range(episodes):
        scenario, cases = probe_scenario(heading=0.7 * ep)
        world = World(scenario, seed=ep)
        rec, trails = run_episode(world, ctl, seed=ep, keep_trails=True)
        if ep == 0:  # the first heading's paths, relative to each start: (T + 1, 24, 2) m
            first_paths = trails - world.starts[None, :, :2]
            first_goals = world.goals - world.starts[:, :2]
        arrived.append(rec.arrived)
        orbit.append(~rec.arrived & (rec.path_length > 3.0))
        times.append(np.where(rec.arrived, rec.finish_step * rec.dt, np.nan))
    arrived, orbit = np.asarray(arrived), np.asarray(orbit)
    by_case = arrived.mean(axis=0)
    out = {
        "policy": policy,
        "sampled": sampled,
        "guard": guard,
        "episodes": episodes,
        "arrive": float(arrived.mean()),
        "orbit": float(orbit.mean()),
        "mean_time_s": float(np.nanmean(times)) if arrived.any() else None,
        "by_distance": {},
        "by_bearing": {},
    }
    out["_paths"], out["_goals"], out["_cases"] = first_paths, first_goals, cases
    for d in DISTANCES:
        out["by_distance"][d] = float(np.mean([by_case[k] for k, c in enumerate(cases) if c[0] == d]))
    for b in sorted({abs(b) for b in BEARINGS_DEG}):
        out["by_bearing"][b] = float(np.mean([by_case[k] for k, c in enumerate(cases) if abs(c[1]) == b]))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--sampled", action="store_true", help="sample actions (Table II's protocol)")
    ap.add_argument("--guard", action="store_true", help="behind lognav.sim.guard (learned policies only)")
    ap.add_argument("--episodes", type=int, default=1, help="headings tried (each rotates every case)")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--plot", help="PNG of each policy's paths at the first heading (one row per policy)")
    args = ap.parse_args()
    rows = []
    print("| policy | arrive | orbit | time (s) | d 0.5 / 0.7 / 0.9 / 1.2 | bearing 45 / 90 / 135 |")
    print("|---|---|---|---|---|---|")
    for p in args.policies:
        r = run(p, args.sampled, args.episodes, args.guard)
        rows.append(r)
        dist = " / ".join(f"{v:.2f}" for v in r["by_distance"].values())
        bear = " / ".join(f"{v:.2f}" for v in r["by_bearing"].values())
        t = "-" if r["mean_time_s"] is None else f"{r['mean_time_s']:.1f}"
        print(f"| {p} | {r['arrive']:.3f} | {r['orbit']:.3f} | {t} | {dist} | {bear} |", flush=True)
    if args.plot:
        plot(rows, args.plot)
    if args.json:
        with open(args.json, "w") as f:
            json.dump([{k: v for k, v in r.items() if not k.startswith("_")} for r in rows], f, indent=1)


def plot(rows: list[dict], path: str) -> None:
    """One row per policy, one panel per goal distance: the six bearings' paths, goals and tolerances."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(
        len(rows), len(DISTANCES), figsize=(3 * len(DISTANCES), 3 * len(rows)), squeeze=False
    )
    for i, r in enumerate(rows):
        for j, d in enumerate(DISTANCES):
            ax = axes[i, j]
            for k, (dk, _) in enumerate(r["_cases"]):
                if dk != d:
                    continue
                (line,) = ax.plot(r["_paths"][:, k, 0], r["_paths"][:, k, 1], lw=0.8)
                g = r["_goals"][k]
                ax.add_patch(plt.Circle(g, GOAL_TOLERANCE, fill=False, color=line.get_color(), ls="--"))
                ax.plot(*g, "x", color=line.get_color())
            ax.plot(0, 0, "k>", ms=8)
            ax.set_aspect("equal")
            ax.set_xlim(-2.2, 2.2)
            ax.set_ylim(-2.2, 2.2)
            ax.set_title(
                f"{Path(r['policy']).stem if r['policy'].endswith(('.pt', '.onnx')) else r['policy']}"
                f", goal {d} m",
                fontsize=9,
            )
    fig.suptitle("goal_turn_probe: paths from the start (triangle, facing +x) to goals at +-45/90/135 deg")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    main()
