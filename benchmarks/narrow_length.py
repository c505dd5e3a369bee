"""How Env. a's narrow half depends on its length, which the paper does not give.

`benchmarks/path_lengths.py` shows the paper's robots drove, on Env. a pooled, 0.66-0.71 of the shortest
path any robot has in ours: the paper's Env. a is smaller than ours, and our narrow half (two 5 m deep rooms
joined by a 4 m channel, 1.8 m wide; its shortest paths average 9.5 m) is twice as long as our crowd half
(4.6 m). This script writes `env_a_narrow` with every x coordinate (walls, bounds, the start, goal and
obstacle regions) multiplied by each `--scales` value: the channel's width, the rooms' height, the robots,
the obstacles' count, sizes and clearances and the seeds stay, so 1.0 is the Table II scenario. Below
0.65 the channel cannot hold its 3 obstacles at their 0.6 m clearance. Each policy is evaluated on each
(seeds 0 .. episodes-1, as `lognav eval`), cached as JSON under `--out`, and the script writes
`OUT/narrow_length.md` (with the path bound of each variant), `.csv` and `.png`.

Usage: python benchmarks/narrow_length.py [--policies models/logmap-comb2.pt ... orca]
       [--scales 1.0 0.8 0.65] [--episodes 50] --out DIR
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from corridor_width import label, measure_variants, plot  # noqa: E402
from path_lengths import scenario_bounds  # noqa: E402

from lognav.eval.report import markdown, write_csv  # noqa: E402
from lognav.scenarios.schema import resolve_path  # noqa: E402

DEFAULT_POLICIES = [f"models/{m}-comb2.pt" for m in ("logmap", "gridmap", "sensor", "angular")] + ["orca"]


def narrow_yaml(scale: float) -> dict:
    """env_a_narrow.yaml as a dict with every x coordinate multiplied by `scale`."""
    sc = yaml.safe_load(resolve_path("env_a_narrow").read_text())

    def sx(rect: list) -> list:
        x0, y0, x1, y1 = rect
        return [round(x0 * scale, 6), y0, round(x1 * scale, 6), y1]

    sc["bounds"] = sx(sc["bounds"])
    sc["walls"] = [sx(w) for w in sc["walls"]]
    sc["random_obstacles"] = [{**g, "region": sx(g["region"])} for g in sc["random_obstacles"]]
    sc["robots"]["groups"] = [
        {**g, "start_region": sx(g["start_region"]), "goal_region": sx(g["goal_region"])}
        for g in sc["robots"]["groups"]
    ]
    sc["name"] = f"env_a_narrow_s{scale:.2f}"
    sc["description"] = f"Env. a's narrow half with x scaled by {scale:.2f} (benchmarks/narrow_length.py)"
    return sc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policies", nargs="+", default=DEFAULT_POLICIES)
    ap.add_argument("--scales", nargs="+", type=float, default=[1.0, 0.8, 0.65])
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    variants = [(s, narrow_yaml(s)) for s in args.scales]
    rows = measure_variants(args.policies, variants, args.episodes, args.out, "s{:.2f}")
    bound = {}
    for s, sc in variants:
        bound[s] = float(scenario_bounds(str(args.out / f"{sc['name']}.yaml"), args.episodes).mean())
    for r in rows:
        r["scale"] = r.pop("value")
        r["bound_m"] = bound[r["scale"]]
    head = ["policy"] + [f"x {s:.2f} ({bound[s]:.1f} m)" for s in args.scales]
    table = []
    for p in dict.fromkeys(label(p) for p in args.policies):
        by_s = {r["scale"]: r for r in rows if r["policy"] == p}
        table.append([p] + [f"{by_s[s]['Ar']:.3f} ({by_s[s]['timeout']:.2f})" for s in args.scales])
    text = markdown(head, table)
    text += (
        f"\n\nAr (timeout fraction), {args.episodes} episodes per cell, seeds 0-{args.episodes - 1}. Column: "
        "the x scale and the mean shortest path of its robots (`path_lengths.py`).\n"
    )
    print(text)
    (args.out / "narrow_length.md").write_text(text)
    write_csv(args.out / "narrow_length.csv", rows)
    plot(
        rows,
        args.out / "narrow_length.png",
        key="bound_m",
        reference=bound.get(1.0, max(bound.values())),
        xlabel="mean shortest path (m); dotted: env_a_narrow as in Table II",
        title="Env. a narrow half: arrive rate against its length",
    )


if __name__ == "__main__":
    main()
