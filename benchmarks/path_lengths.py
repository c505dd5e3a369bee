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

The bound: a visibility graph whose nodes are the start, the goal and a 16-gon around every wall end that
circumscribes the robot's disc; an edge is kept if the disc fits along it (sampled every 0.02 m); Dijkstra
from start to goal. Going round the 16-gon instead of the circle adds under 1 cm per corner.

Usage: python benchmarks/path_lengths.py [--episodes 50] [--table results/table2/table2.json] [--out DIR]
Prints a Markdown table (and writes `path_lengths.md` / `.json` under --out).
"""

from __future__ import annotations

import argparse
import heapq
import json
from pathlib import Path

import numpy as np

from lognav.eval.paper import ENVS, METHOD_LABELS, METHODS, TABLE_II
from lognav.sim import World
from lognav.sim.constants import GOAL_TOLERANCE, ROBOT_RADIUS
from lognav.sim.geometry import points_to_segments_distance

SAMPLE_M = 0.02
CORNER_DIRECTIONS = 16


def disc_fits(a, b, walls: np.ndarray, radius: float) -> bool:
    """Whether a disc of `radius` m can move straight from `a` `(2,)` to `b` `(2,)` m past `walls` `(W, 4)`."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if walls.shape[0] == 0:
        return True
    n = max(2, int(np.ceil(np.hypot(*(b - a)) / SAMPLE_M)) + 1)
    pts = a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)
    return bool(points_to_segments_distance(pts, walls).min() >= radius - 1e-9)


def corner_nodes(walls: np.ndarray, radius: float) -> np.ndarray:
    """`(K, 2)` m: a regular polygon of points around every wall end, circumscribing the circle of `radius`
    (so the disc fits along each side), kept where the disc can stand."""
    if walls.shape[0] == 0:
        return np.zeros((0, 2))
    ends = np.unique(np.round(walls.reshape(-1, 2), 9), axis=0)
    ang = np.arange(CORNER_DIRECTIONS) * 2 * np.pi / CORNER_DIRECTIONS
    ring = (
        radius / np.cos(np.pi / CORNER_DIRECTIONS) * (1 + 1e-6) * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    )
    cand = (ends[:, None, :] + ring[None]).reshape(-1, 2)
    return cand[points_to_segments_distance(cand, walls) >= radius]


class PathBound:
    """Shortest disc paths (m) among one scenario's walls; the graph between corner nodes is built once."""

    def __init__(self, walls: np.ndarray, radius: float = ROBOT_RADIUS):
        self.walls = np.asarray(walls, dtype=np.float64).reshape(-1, 4)
        self.radius = radius
        self.nodes = corner_nodes(self.walls, radius)
        k = len(self.nodes)
        self.dist = np.full((k, k), np.inf)
        for i in range(k):
            for j in range(i + 1, k):
                if disc_fits(self.nodes[i], self.nodes[j], self.walls, radius):
                    self.dist[i, j] = self.dist[j, i] = np.hypot(*(self.nodes[i] - self.nodes[j]))

    def length(self, start, goal) -> float:
        """Shortest disc path (m) from `start` `(2,)` to `goal` `(2,)`; inf when there is none."""
        start, goal = np.asarray(start, dtype=np.float64), np.asarray(goal, dtype=np.float64)
        if disc_fits(start, goal, self.walls, self.radius):
            return float(np.hypot(*(goal - start)))
        k = len(self.nodes)
        from_start = np.array([self._leg(start, p) for p in self.nodes])
        to_goal = np.array([self._leg(p, goal) for p in self.nodes])
        best = np.full(k, np.inf)
        heap = [(d, i) for i, d in enumerate(from_start) if np.isfinite(d)]
        heapq.heapify(heap)
        total = np.inf
        while heap:
            d, i = heapq.heappop(heap)
            if d >= best[i] or d >= total:
                continue
            best[i] = d
            total = min(total, d + to_goal[i])
            for j in np.flatnonzero(np.isfinite(self.dist[i])):
                if d + self.dist[i, j] < best[j]:
                    heapq.heappush(heap, (d + self.dist[i, j], j))
        return float(total)

    def _leg(self, a, b) -> float:
        return float(np.hypot(*(b - a))) if disc_fits(a, b, self.walls, self.radius) else np.inf


def scenario_bounds(scenario: str, episodes: int) -> np.ndarray:
    """`(episodes * N,)` m: the shortest disc path to within the goal tolerance, per robot and episode."""
    world = World.from_scenario(scenario, seed=0)
    bound = PathBound(world.walls, world.radius)
    out = []
    for seed in range(episodes):
        world.reset(seed)
        for s, g in zip(world.starts[:, :2], world.goals, strict=True):
            out.append(max(0.0, bound.length(s, g) - GOAL_TOLERANCE))
    return np.asarray(out)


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
    f = lambda x, d=2: "-" if x is None else f"{x:.{d}f}"  # noqa: E731
    lines = [
        f"Shortest disc path among the walls (m, mean over {args.episodes} episodes' robots, to within "
        f"{GOAL_TOLERANCE} m of the goal) against Atd (m). Ratio = Atd / bound.",
        "",
        "| Env. | scenario | bound (m) | method | our Atd | our ratio | paper Atd | paper ratio |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['env']} | {r['scenario']} | {f(r['bound_m'])} | {r['method']} | {f(r['our_Atd'])} | "
            f"{f(r['our_ratio'])} | {f(r['paper_Atd'])} | {f(r['paper_ratio'])} |"
        )
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "path_lengths.md").write_text(text)
        (args.out / "path_lengths.json").write_text(json.dumps({"bounds": bounds, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
