"""Session 22's `crowd12-comb1` trial against this CPU's log-map draws of the shipped recipe (rules.md).

Reads `crowd12-comb1_s<S>/eval_sampled_50ep.json` (Table II's sampled protocol, 50 episodes) for the seeds
present and the baselines below; prints the table, the paired changes and the rule's verdict.

Usage: python benchmarks/results/session22-crowd12/summarize.py > benchmarks/results/session22-crowd12/summary.md
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
SCENARIOS = ("circle1", "circle2", "cross", "corridor")
BASELINES = {
    1: "benchmarks/results/session16-sampled/seeds/logmap-comb1_s1.sampled.json",
    2: "benchmarks/results/session16-sampled/seeds/logmap-comb1_s2.sampled.json",
    3: "benchmarks/results/session17-sampled-test/logmap-comb1_s3.recovered.json",
    0: "benchmarks/results/session17-sampled-test/score/logmap-comb1-es_s0-epoch_0120.json",
}
"""The log map's draws on this CPU (Intel): seeds 1, 2 session 16, seeds 3, 0 session 17 (seed 0: the
epoch-120 checkpoint, its best.pt under the shipped rule)."""
CORRIDOR_GAIN, BD_FLOOR = 0.25, -0.03  # rules.md


def cells(path: Path) -> list[float]:
    data = json.loads(path.read_text())
    return [data[sc]["Ar"] for sc in SCENARIOS]


def main() -> None:
    print("| seed | method | circle1 | circle2 | cross | corridor | b-d mean | robot collisions b / c / d |")
    print("|---|---|---|---|---|---|---|---|")
    corridor, bd = [], []
    for seed, base in BASELINES.items():
        trial = HERE / f"crowd12-comb1_s{seed}/eval_sampled_50ep.json"
        if not trial.exists():
            continue
        pair = []
        for name, path in (("log map", ROOT / base), ("crowd12", trial)):
            ar = cells(path)
            data = json.loads(path.read_text())
            hits = " / ".join(f"{data[sc]['collision_robot']:.3f}" for sc in SCENARIOS[:3])
            row = " | ".join(f"{v:.3f}" for v in ar)
            print(f"| {seed} | {name} | {row} | {statistics.mean(ar[:3]):.3f} | {hits} |")
            pair.append(ar)
        corridor.append(pair[1][3] - pair[0][3])
        bd.append(statistics.mean(pair[1][:3]) - statistics.mean(pair[0][:3]))
    print()
    print(
        "paired corridor gains: "
        + ", ".join(f"{g:+.3f}" for g in corridor)
        + f" (mean {statistics.mean(corridor):+.3f})"
    )
    print("paired b-d changes: " + ", ".join(f"{g:+.3f}" for g in bd) + f" (mean {statistics.mean(bd):+.3f})")
    if len(corridor) < 3:
        verdict = "fewer than 3 seeds: nothing decided"
    elif statistics.mean(corridor) >= CORRIDOR_GAIN and statistics.mean(bd) >= BD_FLOOR:
        verdict = "adopted for a re-ship of the whole Comb1 set (both conditions hold)"
    else:
        verdict = "not adopted"
    print(
        f"rule ({len(corridor)} seeds; corridor mean >= +{CORRIDOR_GAIN}, b-d mean >= {BD_FLOOR}): {verdict}"
    )


if __name__ == "__main__":
    main()
