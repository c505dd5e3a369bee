"""Observation 4: the shipped recipe's seed 0 resumed from epoch 250 to the paper's 800.

    python benchmarks/results/session29-selection/long_run.py [RUN_DIR]

Reads the run's `log.csv` (in-training test reach and wall time of every tested epoch; best.pt's epoch is
the trainer's pick from it: the highest reach, ties to the later epoch) and `sweep_circle2/sweep.csv`
(`benchmarks/checkpoint_sweep.py RUN --scenario circle2 --episodes 20 --sampled`), all copied here by
default (`long-run/`). Prints a table by epoch and the summary lines.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main() -> None:
    run = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "long-run"
    log = {int(r["epoch"]): r for r in csv.DictReader(open(run / "log.csv"))}
    sweep = {int(r["epoch"]): r for r in csv.DictReader(open(run / "sweep_circle2" / "sweep.csv"))}
    tested = [e for e in sorted(log) if log[e]["ReachRate"] not in ("", "nan")]
    best = max(
        reversed(tested), key=lambda e: float(log[e]["ReachRate"])
    )  # the trainer's rule: ties to the later
    print(
        "| epoch | wall (min) | test reach (10 + 10 episodes, mean action) | circle2 Ar (20 sampled episodes) |"
    )
    print("|---|---|---|---|")
    for e in sorted(sweep):
        mark = " (best.pt)" if e == best else ""
        print(
            f"| {e}{mark} | {float(log[e]['wall_time']) / 60:.1f} | {float(log[e]['ReachRate']):.3f} | "
            f"{float(sweep[e]['circle2_Ar']):.3f} |"
        )
    late = [e for e in sorted(sweep) if e > 250]
    top = max(late, key=lambda e: float(sweep[e]["circle2_Ar"]))
    hit = [e for e in sorted(sweep) if float(sweep[e]["circle2_Ar"]) >= 0.9]
    print(
        f"\nbest.pt: epoch {best}; best circle2 after 250: epoch {top} ({float(sweep[top]['circle2_Ar']):.3f}); "
        f"checkpoints with circle2 >= 0.9: {hit or 'none'}"
    )
    print(
        f"test reach after 250: mean {sum(float(log[e]['ReachRate']) for e in late) / len(late):.3f}, "
        f"max {max(float(log[e]['ReachRate']) for e in late):.3f}; wall time at 800: "
        f"{float(log[max(log)]['wall_time']) / 60:.1f} min"
    )


if __name__ == "__main__":
    main()
