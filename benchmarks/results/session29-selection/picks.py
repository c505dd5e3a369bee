"""Offline re-selection of best.pt with other in-training test worlds (rule 1, observation 3).

    python benchmarks/results/session29-selection/picks.py

Reads session 28's `reselect_sS.json` (crowd and circle counts of every tested checkpoint of the shipped
recipe's seeds 0-3; their first 10 episodes are the logged test), this folder's `val_sS.json`
(crowd_walls12) and `valn_logmap-comb1_sS.json` (narrow), 10 episodes each (`validation_counts.py`).
Prints per seed each test's reach by epoch and its pick (ties to the later epoch), and for seeds 0 and 1
each test's correlation over epochs 80-250 with session 28's swept Ar (20 sampled episodes per scenario).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
S28 = HERE.parent / "session28-test-size"
TESTS = {  # label: the worlds pooled
    "crowd + circle (shipped)": ["crowd", "circle"],
    "crowd_walls12": ["crowd_walls12"],
    "crowd_walls12 + circle (rule 1)": ["crowd_walls12", "circle"],
    "narrow": ["narrow"],
    "crowd + circle + narrow (obs. 3)": ["crowd", "circle", "narrow"],
}


def counts_by_epoch(path: Path) -> dict[int, dict]:
    return {r["epoch"]: r["counts"] for r in json.loads(path.read_text())["rows"]}


def pooled(counts: dict, names: list[str], episodes: int = 10) -> float:
    rows = [c for n in names for c in counts[n][:episodes]]
    return sum(c[0] for c in rows) / sum(c[1] for c in rows)


def pick(scores: dict[int, float]) -> int:
    return max(sorted(scores, reverse=True), key=lambda e: scores[e])  # ties to the later epoch


def main() -> None:
    for seed in range(4):
        counts = counts_by_epoch(S28 / f"reselect_s{seed}.json")
        for extra in (HERE / f"val_s{seed}.json", HERE / f"valn_logmap-comb1_s{seed}.json"):
            for e, c in counts_by_epoch(extra).items():
                counts[e] = {**counts[e], **c}
        epochs = sorted(counts)
        scores = {label: {e: pooled(counts[e], names) for e in epochs} for label, names in TESTS.items()}
        print(f"\nseed {seed}: " + "; ".join(f"{label} picks {pick(s)}" for label, s in scores.items()))
        print(f"  {'epoch':34s}" + " ".join(f"{e:5d}" for e in epochs))
        for label, s in scores.items():
            print(f"  {label:34s}" + " ".join(f"{s[e]:5.2f}" for e in epochs))
        sweep = S28 / f"sweep_s{seed}" / "sweep.csv"
        if not sweep.exists():
            continue
        rows = {int(r["epoch"]): r for r in csv.DictReader(open(sweep))}
        late = [e for e in epochs if e >= 80 and e in rows]
        for col in ("circle1_Ar", "circle2_Ar", "cross_Ar", "corridor_Ar"):
            y = [float(rows[e][col]) for e in late]
            corr = "  ".join(
                f"{label.split(' (')[0]} {np.corrcoef([s[e] for e in late], y)[0, 1]:+.2f}"
                for label, s in scores.items()
            )
            print(f"  correlation over epochs 80-250 with {col}: {corr}")


if __name__ == "__main__":
    main()
