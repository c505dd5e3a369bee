"""Do the Intel and AMD draws of the shipped Comb1 log-map config train differently where they train?

    cd benchmarks/results/session35-margin && python cpu_training_stats.py > cpu_training_stats.md

Reads the committed log.csv of the six Intel Xeon draws (sessions 22-23, seeds 0-5) and the eight default-
kernel AMD EPYC draws (sessions 31, 33, 34, seeds 0-7) and prints, per window of epochs, each training
statistic's mean over the draws of each CPU (sd across draws) and a two-sided Mann-Whitney p. Then the
epoch best.pt was taken from (the best in-training test reach, ties to the later epoch as the trainer does).
No new runs; a check for session 32's open question (where do the CPUs part?).
"""

from __future__ import annotations

import csv
import math
import statistics
from pathlib import Path

from scipy.stats import mannwhitneyu

RESULTS = Path(__file__).resolve().parent.parent
INTEL = [RESULTS / f"session22-crowd12/crowd12-comb1_s{s}" for s in range(4)] + [
    RESULTS / f"session23-crowd12-confirm/crowd12-comb1_s{s}" for s in (4, 5)
]
AMD = (
    [RESULTS / f"session31-linear/ship_s{s}" for s in range(4)]
    + [RESULTS / "session33-wide/ship_s4"]
    + [RESULTS / f"session34-wide-confirm/ship_s{s}" for s in (5, 6, 7)]
)
FIELDS = ("EpRet", "TrainReach", "TrainCollide", "TrainTimeout", "ReachRate", "pi_loss", "v_loss", "entropy")
FIELDS += ("kl", "clipfrac", "log_std_v", "log_std_w", "episodes")
WINDOWS = ((1, 10), (11, 60), (61, 120), (121, 250))


def rows(run: Path) -> list[dict]:
    with open(run / "log.csv", newline="") as f:
        return list(csv.DictReader(f))


def window_mean(log: list[dict], field: str, first: int, last: int) -> float:
    """Mean of `field` over epochs first-last (rows without a value, e.g. untested epochs, skipped)."""
    v = [float(r[field]) for r in log if first <= int(r["epoch"]) <= last and r.get(field) not in (None, "")]
    v = [x for x in v if not math.isnan(x)]
    return sum(v) / len(v) if v else math.nan


def best_epoch(log: list[dict]) -> int:
    tested = [(float(r["ReachRate"]), int(r["epoch"])) for r in log if r["ReachRate"] not in ("", "nan")]
    return max(tested)[1]


def main() -> None:
    logs = {"Intel": [rows(r) for r in INTEL], "AMD": [rows(r) for r in AMD]}
    print(f"Intel Xeon draws: {len(INTEL)}, AMD EPYC draws: {len(AMD)} (the shipped Comb1 log-map config)\n")
    for first, last in WINDOWS:
        print(f"\n### Epochs {first}-{last}\n")
        print("| statistic | Intel mean (sd) | AMD mean (sd) | Mann-Whitney p |")
        print("|---|---|---|---|")
        for field in FIELDS:
            cells, groups = [], []
            for cpu in ("Intel", "AMD"):
                v = [window_mean(log, field, first, last) for log in logs[cpu]]
                v = [x for x in v if not math.isnan(x)]
                groups.append(v)
                cells.append(f"{statistics.mean(v):.4f} ({statistics.stdev(v):.4f})" if len(v) > 1 else "-")
            if cells[0] == "-" or cells[1] == "-":
                continue
            p = mannwhitneyu(*groups).pvalue if len(set(groups[0] + groups[1])) > 1 else 1.0
            print(f"| {field} | {cells[0]} | {cells[1]} | {p:.3f} |")
    print("\n### best.pt's epoch\n")
    for cpu in ("Intel", "AMD"):
        epochs = [best_epoch(log) for log in logs[cpu]]
        print(f"- {cpu}: {', '.join(map(str, epochs))} (mean {statistics.mean(epochs):.0f})")


if __name__ == "__main__":
    main()
