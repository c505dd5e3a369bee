"""Session 23's confirmation of `crowd_walls12` on fresh seeds 4 and 5 (rules.md), with session 22's seeds 0-3.

Reads each run's `eval_sampled_50ep.json` (Table II's sampled protocol, 50 episodes): seeds 4 and 5 of both
recipes from this folder, seeds 0-3 from `../session22-crowd12/` and the log-map draws it was paired with.
Prints the table, the paired changes and the rule's verdict.

Usage (from the repository root):
    python benchmarks/results/session23-crowd12-confirm/summarize.py \
        > benchmarks/results/session23-crowd12-confirm/summary.md
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
SCENARIOS = ("circle1", "circle2", "cross", "corridor")
PAIRS: dict[int, tuple[Path, Path]] = {
    0: (
        RESULTS / "session17-sampled-test/score/logmap-comb1-es_s0-epoch_0120.json",
        RESULTS / "session22-crowd12/crowd12-comb1_s0/eval_sampled_50ep.json",
    ),
    1: (
        RESULTS / "session16-sampled/seeds/logmap-comb1_s1.sampled.json",
        RESULTS / "session22-crowd12/crowd12-comb1_s1/eval_sampled_50ep.json",
    ),
    2: (
        RESULTS / "session16-sampled/seeds/logmap-comb1_s2.sampled.json",
        RESULTS / "session22-crowd12/crowd12-comb1_s2/eval_sampled_50ep.json",
    ),
    3: (
        RESULTS / "session17-sampled-test/logmap-comb1_s3.recovered.json",
        RESULTS / "session22-crowd12/crowd12-comb1_s3/eval_sampled_50ep.json",
    ),
    4: (HERE / "logmap-comb1_s4/eval_sampled_50ep.json", HERE / "crowd12-comb1_s4/eval_sampled_50ep.json"),
    5: (HERE / "logmap-comb1_s5/eval_sampled_50ep.json", HERE / "crowd12-comb1_s5/eval_sampled_50ep.json"),
}
"""seed -> (log-map draw, crowd12 draw), all on this Intel Xeon; seed 0's log map is the epoch-120 checkpoint,
its best.pt under the shipped selection rule (session 22)."""
FRESH = (4, 5)
FRESH_CORRIDOR_GAIN, FRESH_BD_FLOOR, POOLED_CORRIDOR_GAIN = 0.20, -0.03, 0.20  # rules.md


def main() -> None:
    print("| seed | method | circle1 | circle2 | cross | corridor | b-d mean | robot collisions b / c / d |")
    print("|---|---|---|---|---|---|---|---|")
    corridor: dict[int, float] = {}
    bd: dict[int, float] = {}
    by_recipe: dict[str, list[list[float]]] = {"log map": [], "crowd12": []}
    for seed, paths in PAIRS.items():
        if not all(p.exists() for p in paths):
            continue
        ars = []
        for name, path in zip(("log map", "crowd12"), paths, strict=True):
            data = json.loads(path.read_text())
            ar = [data[sc]["Ar"] for sc in SCENARIOS]
            hits = " / ".join(f"{data[sc]['collision_robot']:.3f}" for sc in SCENARIOS[:3])
            row = " | ".join(f"{v:.3f}" for v in ar)
            print(f"| {seed} | {name} | {row} | {statistics.mean(ar[:3]):.3f} | {hits} |")
            ars.append(ar)
            by_recipe[name].append(ar)
        corridor[seed] = ars[1][3] - ars[0][3]
        bd[seed] = statistics.mean(ars[1][:3]) - statistics.mean(ars[0][:3])
    print()
    print(
        "| recipe, mean (sd) over the seeds above | circle1 | circle2 | cross | corridor | b-d mean | b-e mean |"
    )
    print("|---|---|---|---|---|---|---|")
    for name, rows in by_recipe.items():
        cols = [
            *zip(*rows, strict=True),
            [statistics.mean(r[:3]) for r in rows],
            [statistics.mean(r) for r in rows],
        ]
        print(
            f"| {name} | "
            + " | ".join(f"{statistics.mean(c):.3f} ({statistics.stdev(c):.3f})" for c in cols)
            + " |"
        )
    print()
    for label, changes in (("corridor gain", corridor), ("b-d change", bd)):
        print(f"- paired {label}: " + ", ".join(f"seed {s} {g:+.3f}" for s, g in changes.items()))
    if not all(s in corridor for s in FRESH):
        print("\nrule: seeds 4 and 5 not both finished: nothing decided")
        return
    fresh_corridor = statistics.mean(corridor[s] for s in FRESH)
    fresh_bd = statistics.mean(bd[s] for s in FRESH)
    pooled = statistics.mean(corridor.values())
    checks = (
        (
            f"seeds 4-5 corridor mean gain {fresh_corridor:+.3f} >= +{FRESH_CORRIDOR_GAIN}",
            fresh_corridor >= FRESH_CORRIDOR_GAIN,
        ),
        (f"seeds 4-5 b-d mean change {fresh_bd:+.3f} >= {FRESH_BD_FLOOR}", fresh_bd >= FRESH_BD_FLOOR),
        (
            f"{len(corridor)}-seed corridor mean gain {pooled:+.3f} >= +{POOLED_CORRIDOR_GAIN}",
            pooled >= POOLED_CORRIDOR_GAIN,
        ),
    )
    print()
    for text, ok in checks:
        print(f"- {text}: {'holds' if ok else 'fails'}")
    verdict = "adopted for a re-ship of the whole Comb1 set" if all(ok for _, ok in checks) else "not adopted"
    print(f"\nrule: {verdict}")


if __name__ == "__main__":
    main()
