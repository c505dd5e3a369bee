"""Do the Intel and AMD draws of the shipped Comb1 log-map config train differently where they train?

    cd benchmarks/results/session35-margin && python cpu_training_stats.py > cpu_training_stats.md

Reads the committed log.csv of the six Intel Xeon draws (sessions 22-23, seeds 0-5) and the eight default-
kernel AMD EPYC draws (sessions 31, 33, 34, seeds 0-7) and prints, per window of epochs, each training
statistic's mean over the draws of each CPU (sd across draws) and a two-sided Mann-Whitney p. Then the
epoch best.pt was taken from (session 30's `log_stats`: the best in-training test reach, ties to the later
epoch as the trainer does).
No new runs; a check for session 32's open question (where do the CPUs part?).
"""

from __future__ import annotations

import importlib.util
import math
import statistics
from pathlib import Path

from scipy.stats import mannwhitneyu

HERE = Path(__file__).resolve().parent
FIELDS = ("EpRet", "TrainReach", "TrainCollide", "TrainTimeout", "ReachRate", "pi_loss", "v_loss", "entropy")
FIELDS += ("kl", "clipfrac", "log_std_v", "log_std_w", "episodes")
WINDOWS = ((1, 10), (11, 60), (61, 120), (121, 250))


def helpers():
    """(session 30's summarize.py, session 32's, the Intel runs, the AMD runs): the run folders come from the
    helpers that every later session pairs with (session 30's `shipped_run`, session 34's `ship_run`);
    session 32's brings `log_rows` and `window_mean`."""
    spec = importlib.util.spec_from_file_location("s35", HERE / "summarize.py")
    s35 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s35)
    s34 = s35.session34()
    s33 = s34.session33()
    s32 = s33.session32()
    s30 = s32.load("session30-batch", "s30")
    return (
        s30,
        s32,
        [s30.shipped_run(seed) for seed in range(6)],
        [s34.ship_run(seed, s33) for seed in range(8)],
    )


def main() -> None:
    s30, s32, intel, amd = helpers()
    runs = {"Intel": intel, "AMD": amd}
    logs = {cpu: [s32.log_rows(r) for r in folders] for cpu, folders in runs.items()}
    print(f"Intel Xeon draws: {len(intel)}, AMD EPYC draws: {len(amd)} (the shipped Comb1 log-map config)\n")
    for first, last in WINDOWS:
        print(f"\n### Epochs {first}-{last}\n")
        print("| statistic | Intel mean (sd) | AMD mean (sd) | Mann-Whitney p |")
        print("|---|---|---|---|")
        for field in FIELDS:
            cells, groups = [], []
            for cpu in ("Intel", "AMD"):
                v = [s32.window_mean(log, field, first, last) for log in logs[cpu]]
                v = [x for x in v if not math.isnan(x)]
                groups.append(v)
                cells.append(f"{statistics.mean(v):.4f} ({statistics.stdev(v):.4f})" if len(v) > 1 else "-")
            if cells[0] == "-" or cells[1] == "-":
                continue
            p = mannwhitneyu(*groups).pvalue if len(set(groups[0] + groups[1])) > 1 else 1.0
            print(f"| {field} | {cells[0]} | {cells[1]} | {p:.3f} |")
    print("\n### best.pt's epoch\n")
    for cpu in ("Intel", "AMD"):
        epochs = [s30.log_stats(run / "log.csv")[1] for run in runs[cpu]]
        print(f"- {cpu}: {', '.join(map(str, epochs))} (mean {statistics.mean(epochs):.0f})")


if __name__ == "__main__":
    main()
