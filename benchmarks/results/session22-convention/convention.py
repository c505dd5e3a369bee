"""Do our policies pass oncoming robots on a consistent side (a traffic convention)?

Hypothesis behind it (session 22): Env. e fails by head-on meetings in a 1.2 m corridor, where two robots
only pass if both step aside to *opposite* walls, i.e. both keep right or both keep left. A shared policy
that keeps one side in open space would do that by itself; one that picks a side from small asymmetries
would meet head on half the time.

Probe: `pair_open` (two robots 5.5 m apart swap head on in an empty room, +-0.3 m lateral jitter, heading
noise 0.2 rad) and `pair_corridor` (the same swap through Env. e's corridor), 40 episodes each, actions
sampled as in Table II. For each open-room episode where the two robots meet (their x order flips), the
side is the sign of y2 - y1 at the flip: + both kept right, - both kept left. In the corridor: the share
of collisions that are robot-robot, and the pair's lateral separation |y1 - y2| at the step where they are
level in x (the median over episodes; two discs pass only if it is above 0.34 m).

Usage: python convention.py POLICY... > convention.md   (seeds 0..39; about 20 s per policy)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import yaml

from lognav.eval.controllers import make_controller
from lognav.eval.metrics import aggregate
from lognav.eval.runner import run_episode
from lognav.scenarios.schema import resolve_path
from lognav.sim import World

HERE = Path(__file__).parent
EPISODES = 40


def pair_scenarios() -> dict[str, Path]:
    pair = {
        "placement": "groups",
        "groups": [
            {"count": 1, "start_region": [-3.0, -0.3, -2.5, 0.3], "goal_region": [2.5, -0.3, 3.0, 0.3]},
            {"count": 1, "start_region": [2.5, -0.3, 3.0, 0.3], "goal_region": [-3.0, -0.3, -2.5, 0.3]},
        ],
        "min_separation": 0.8,
        "obstacle_clearance": 0.15,
        "heading": "toward_goal",
        "heading_noise": 0.2,
    }
    open_room = {
        "name": "pair_open",
        "description": "two robots swap head on in an empty room (session 22 convention probe)",
        "time_limit": 30.0,
        "bounds": [-5.0, -3.0, 5.0, 3.0],
        "walls": [[-5, -3, 5, -3], [5, -3, 5, 3], [5, 3, -5, 3], [-5, 3, -5, -3]],
        "robots": pair,
    }
    corr = yaml.safe_load(resolve_path("corridor").read_text())
    corr.update(
        name="pair_corridor", description="one robot each way through Env. e's corridor", time_limit=30.0
    )
    corr["robots"] = {
        **pair,
        "groups": [
            {"count": 1, "start_region": [-4.0, -0.5, -3.0, 0.5], "goal_region": [3.0, -0.5, 4.0, 0.5]},
            {"count": 1, "start_region": [3.0, -0.5, 4.0, 0.5], "goal_region": [-4.0, -0.5, -3.0, 0.5]},
        ],
    }
    out = {}
    for sc in (open_room, corr):
        p = HERE / f"{sc['name']}.yaml"
        p.write_text(yaml.safe_dump(sc, sort_keys=False, default_flow_style=None))
        out[sc["name"]] = p
    return out


def probe(policy: str, scenarios: dict[str, Path]) -> dict:
    ctrl = make_controller(policy, deterministic=False)
    row = {}
    for name, path in scenarios.items():
        world = World.from_scenario(path, seed=0)
        records, sides, seps = [], [], []
        for s in range(EPISODES):
            rec, tr = run_episode(world, ctrl, s, keep_trails=True)
            records.append(rec)
            dx = tr[:, 0, 0] - tr[:, 1, 0]  # robot 0 starts left (dx < 0)
            level = int(np.argmin(np.abs(dx)))  # where the two are level in x
            seps.append(abs(tr[level, 0, 1] - tr[level, 1, 1]))
            flip = np.nonzero(np.sign(dx[1:]) != np.sign(dx[:-1]))[0]
            if flip.size:
                k = flip[0] + 1
                sides.append(np.sign(tr[k, 1, 1] - tr[k, 0, 1]))
        m = aggregate(records)
        row[name] = {
            "Ar": m["Ar"],
            "coll": m["collision"],
            "robot": m["collision_robot"] / m["collision"] if m["collision"] else float("nan"),
            "sep": float(np.median(seps)),
            "met": len(sides),
            "right": float(np.mean(np.array(sides) > 0)) if sides else float("nan"),
        }
    return row


def main(policies: list[str]) -> None:
    scen = pair_scenarios()
    print(
        "| policy | open: Ar (collided) | open: meetings | open: share kept right | corridor: Ar (collided) "
        "| corridor: share of collisions robot-robot | corridor: lateral separation when level (m, median) |"
    )
    print("|---|---|---|---|---|---|---|")
    for p in policies:
        r = probe(p, scen)
        o, c = r["pair_open"], r["pair_corridor"]
        robot = "-" if np.isnan(c["robot"]) else f"{c['robot']:.2f}"
        print(
            f"| {p} | {o['Ar']:.3f} ({o['coll']:.3f}) | {o['met']} | {o['right']:.2f} "
            f"| {c['Ar']:.3f} ({c['coll']:.3f}) | {robot} | {c['sep']:.2f} |",
            flush=True,
        )


if __name__ == "__main__":
    main(sys.argv[1:])
