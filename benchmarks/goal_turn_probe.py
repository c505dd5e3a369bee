"""Can a policy reach a goal that lies beside it? (session 26; the goal-circling lead of session 25)

    python benchmarks/goal_turn_probe.py models/logmap-comb1.pt models/sensor-comb1.pt
    python benchmarks/goal_turn_probe.py --sampled --episodes 4 models/*-comb1.pt

One world, no obstacles, robots 9 m apart (beyond the 6 m lidar range: each drives alone). Each robot
starts with its goal at distance d in {0.5, 0.7, 0.9, 1.2} m and bearing b in {+-45, +-90, +-135} degrees
in its own frame: 24 cases, 20 s each. At full speed a robot turns on a circle of radius
V_MAX / W_MAX = 0.67 m, so a goal beside it at d <= 1.0 m is inside that circle for some bearings and can
only be reached by slowing down. Prints the arrive rate per distance and bearing and the share of robots
that drove past 3 m without arriving ("orbit"). `--sampled` draws actions as Table II does, seeded.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.scenarios.schema import Scenario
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


def run(policy: str, sampled: bool, episodes: int) -> dict:
    ctl = make_controller(policy, deterministic=not sampled)
    arrived, orbit, times = [], [], []
    for ep in range(episodes):
        scenario, cases = probe_scenario(heading=0.7 * ep)
        world = World(scenario, seed=ep)
        ctl.reset(world)
        while not world.done:
            world.step(ctl.act(world))
        arrived.append(world.arrived.copy())
        orbit.append(~world.arrived & (world.path_length > 3.0))
        times.append(np.where(world.arrived, world.finish_step * world.dt, np.nan))
    arrived, orbit = np.asarray(arrived), np.asarray(orbit)
    by_case = arrived.mean(axis=0)
    out = {"policy": policy, "sampled": sampled, "episodes": episodes, "arrive": float(arrived.mean()),
           "orbit": float(orbit.mean()), "mean_time_s": float(np.nanmean(times)) if arrived.any() else None,
           "by_distance": {}, "by_bearing": {}}
    for d in DISTANCES:
        out["by_distance"][d] = float(np.mean([by_case[k] for k, c in enumerate(cases) if c[0] == d]))
    for b in sorted({abs(b) for b in BEARINGS_DEG}):
        out["by_bearing"][b] = float(np.mean([by_case[k] for k, c in enumerate(cases) if abs(c[1]) == b]))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--sampled", action="store_true", help="sample actions (Table II's protocol)")
    ap.add_argument("--episodes", type=int, default=1, help="headings tried (each rotates every case)")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    rows = []
    print("| policy | arrive | orbit | time (s) | d 0.5 / 0.7 / 0.9 / 1.2 | bearing 45 / 90 / 135 |")
    print("|---|---|---|---|---|---|")
    for p in args.policies:
        r = run(p, args.sampled, args.episodes)
        rows.append(r)
        dist = " / ".join(f"{v:.2f}" for v in r["by_distance"].values())
        bear = " / ".join(f"{v:.2f}" for v in r["by_bearing"].values())
        t = "-" if r["mean_time_s"] is None else f"{r['mean_time_s']:.1f}"
        print(f"| {p} | {r['arrive']:.3f} | {r['orbit']:.3f} | {t} | {dist} | {bear} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
