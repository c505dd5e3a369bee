"""The shortest path each test scenario allows, against the Atd of the paper's Table II.

The paper gives the counts and, for the circles, the radii of its test scenarios, but not their areas; ours
were sized in session 1 (each file says how). Atd, the mean path length of the robots that arrive, is the one
number in Table II that says how far apart the paper's starts and goals were. A path can be no shorter than
the shortest collision-free path of the robot's disc (radius 0.17 m) from its start to within the goal
tolerance (0.3 m) of its goal. This script computes that bound per robot over the episodes `lognav eval`
runs (seeds 0 .. episodes-1), taking the walls into account but not the random obstacles or the other
robots (so it is a lower bound), and divides Atd by it:
- the paper's Atd over our bound, per method: below 1 means the paper's robots drove less than any robot
  could in our scenario, so the paper's scenario is smaller than ours;
- our Atd over our bound (from `results/table2/table2.json`): the detour our policies make.
On the circles, whose radii the paper gives, the two ratios can be compared directly.

The bound is `lognav.sim.geodesic.Geodesic` (a visibility graph round the wall ends, exact clearance tests).

Usage: python benchmarks/path_lengths.py [--episodes 50] [--table results/table2/table2.json] [--out DIR]
Prints a Markdown table (and writes `path_lengths.md` / `.json` under --out).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from lognav.eval.paper import ENVS, METHOD_LABELS, METHODS, TABLE_II
from lognav.eval.report import markdown
from lognav.sim import World
from lognav.sim.constants import GOAL_TOLERANCE
from lognav.sim.geodesic import Geodesic


def scenario_bounds(scenario: str, episodes: int) -> np.ndarray:
    """`(episodes * N,)` m: the shortest disc path to within the goal tolerance, per robot and episode."""
    world = World.from_scenario(scenario, seed=0)
    bound = Geodesic(world.walls, world.radius)
    out = []
    for seed in range(episodes):
        world.reset(seed)
        out.append(np.maximum(0.0, bound.distance(world.starts[:, :2], world.goals) - GOAL_TOLERANCE))
    return np.concatenate(out)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--table", type=Path, default=Path("results/table2/table2.json"))
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    ours = {}
    if args.table.exists():
        for r in json.loads(args.table.read_text())["rows"]:
            ours[(r["scenario"], r["method"])] = r
    rows, bounds = [], {}
    for env, spec in ENVS.items():
        per = {sc: scenario_bounds(sc, args.episodes) for sc in spec["scenarios"]}
        bounds.update({sc: float(v.mean()) for sc, v in per.items()})
        pooled = float(np.concatenate(list(per.values())).mean())
        names = list(spec["scenarios"]) + (["+".join(spec["scenarios"])] if len(per) > 1 else [])
        for sc in names:
            b = pooled if "+" in sc else bounds[sc]
            for m in METHODS:
                label = METHOD_LABELS[m]
                our = ours.get((sc, label), {}).get("Atd")
                paper = TABLE_II[env][m][2] if sc == names[-1] else None
                rows.append(
                    {
                        "env": env,
                        "scenario": sc,
                        "method": label,
                        "bound_m": b,
                        "our_Atd": our,
                        "our_ratio": None if our is None else our / b,
                        "paper_Atd": paper,
                        "paper_ratio": None if paper is None else paper / b,
                    }
                )
    f = lambda x: "-" if x is None else f"{x:.2f}"  # noqa: E731
    cols = ("env", "scenario", "bound_m", "method", "our_Atd", "our_ratio", "paper_Atd", "paper_ratio")
    head = ["Env.", "scenario", "bound (m)", "method", "our Atd", "our ratio", "paper Atd", "paper ratio"]
    table = [[r[c] if isinstance(r[c], str) else f(r[c]) for c in cols] for r in rows]
    lines = [
        f"Shortest disc path among the walls (m, mean over {args.episodes} episodes' robots, to within "
        f"{GOAL_TOLERANCE} m of the goal) against Atd (m). Ratio = Atd / bound.",
        "",
        markdown(head, table),
    ]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "path_lengths.md").write_text(text)
        (args.out / "path_lengths.json").write_text(json.dumps({"bounds": bounds, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
