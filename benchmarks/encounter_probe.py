"""Where do two robots alone collide? Pairwise encounters by crossing angle (session 26)

    python benchmarks/encounter_probe.py models/logmap-comb1.pt orca
    python benchmarks/encounter_probe.py --sampled --episodes 10 models/*-comb1.pt

Pairs of robots, 14 m apart from every other pair (beyond the 6 m lidar range), no obstacles. In each pair
robot A drives along +x and robot B crosses A's line at angle c in {45, 90, 135, 180} degrees (180: head on),
both 3 m before the crossing point, B from A's left or right, B's start shifted along its line by
`s` in {-0.6, -0.3, 0, 0.3, 0.6} m (who reaches the crossing first), goals 3 m past it. At full speed both
arrive at the crossing after 5 s; a robot sees the other only inside its 180-degree field of view.
Prints per crossing angle the share of robots that collided, arrived, and the closest centre distance of
the pair (collision: below 0.34 m). `--sampled` draws actions as Table II does, seeded per episode.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.eval.runner import run_episode
from lognav.scenarios.schema import Scenario
from lognav.sim.world import World

ANGLES_DEG = (45, 90, 135, 180)
SIDES = (1, -1)  # B comes from A's left (+1) or right (-1)
SHIFTS = (-0.6, -0.3, 0.0, 0.3, 0.6)
LEG = 3.0  # m from start to the crossing point and from it to the goal
SPACING = 14.0


def encounter_scenario() -> tuple[Scenario, list[tuple[int, int, float]]]:
    """`(scenario, cases)`: 2 robots per case `(angle deg, side, shift m)`; robots 2k (A) and 2k + 1 (B)."""
    starts, goals, cases = [], [], []
    for c in ANGLES_DEG:
        for side in SIDES:
            if c == 180 and side == -1:
                continue  # head on has one side
            for s in SHIFTS:
                cases.append((c, side, s))
    cols = 8
    for k, (c, side, s) in enumerate(cases):
        ox, oy = (k % cols) * SPACING, (k // cols) * SPACING  # the crossing point
        starts.append((ox - LEG, oy, 0.0))
        goals.append((ox + LEG, oy))
        # B's heading: c away from A's (+x), towards A's line from `side` (from the left, +1: turned clockwise)
        hb = np.pi if c == 180 else -side * np.deg2rad(c)
        d = np.array([np.cos(hb), np.sin(hb)])
        back = LEG + s
        starts.append((ox - back * d[0], oy - back * d[1], float(hb)))
        goals.append((ox + LEG * d[0], oy + LEG * d[1]))
    rows = (len(cases) + cols - 1) // cols
    scenario = Scenario.model_validate(
        {
            "name": "encounter_probe",
            "time_limit": 20.0,
            "bounds": [-5.0, -5.0, (cols - 1) * SPACING + 5.0, (rows - 1) * SPACING + 5.0],
            "robots": {"placement": "fixed", "starts": starts, "goals": goals, "min_goal_distance": 0.0},
        }
    )
    return scenario, cases


def run(policy: str, sampled: bool, episodes: int) -> dict:
    ctl = make_controller(policy, deterministic=not sampled)
    scenario, cases = encounter_scenario()
    collided, arrived, closest = [], [], []
    for ep in range(episodes):
        rec, trails = run_episode(World(scenario, seed=ep), ctl, seed=ep, keep_trails=True)  # (T + 1, N, 2)
        collided.append(rec.collided.reshape(-1, 2).any(axis=1))
        arrived.append(rec.arrived.reshape(-1, 2).mean(axis=1))
        closest.append(np.linalg.norm(trails[:, 0::2] - trails[:, 1::2], axis=2).min(axis=0))
    collided, arrived, closest = map(np.asarray, (collided, arrived, closest))
    out = {"policy": policy, "sampled": sampled, "episodes": episodes, "by_angle": {}}
    for c in ANGLES_DEG:
        m = np.array([case[0] == c for case in cases])
        out["by_angle"][c] = {
            "pair_collided": float(collided[:, m].mean()),
            "arrived": float(arrived[:, m].mean()),
            "closest_m": float(np.median(closest[:, m])),
        }
    out["pair_collided"] = float(collided.mean())
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--sampled", action="store_true", help="sample actions (Table II's protocol)")
    ap.add_argument("--episodes", type=int, default=1, help="episodes (seeds 0..K-1; sampled noise differs)")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    head = " | ".join(f"{c} deg" for c in ANGLES_DEG)
    print(f"| policy | pairs collided | {head} (collided / median closest m) |")
    print("|---|---|" + "---|" * len(ANGLES_DEG))
    rows = []
    for p in args.policies:
        r = run(p, args.sampled, args.episodes)
        rows.append(r)
        cells = " | ".join(f"{v['pair_collided']:.2f} / {v['closest_m']:.2f}" for v in r["by_angle"].values())
        print(f"| {p} | {r['pair_collided']:.3f} | {cells} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
