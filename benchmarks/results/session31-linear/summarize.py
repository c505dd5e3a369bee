"""Session 31's tables: the `logmaplinear` trial (Comb1) and the shipped Comb1 config retrained on an AMD EPYC.

    python benchmarks/results/session31-linear/summarize.py

Each `lin_sS/` holds the run's config, log.csv and `eval_sampled_50ep.json` (Table II's protocol: 50
episodes, sampled actions, on circle1 / circle2 / cross / corridor). The comparison runs are
`../session22-crowd12/crowd12-comb1_sS/` (Intel draws; this session ran on an AMD EPYC, so not pairs). The
table is session 30's (`../session30-batch/summarize.py`, `comb1_table`): Ar per environment, b-d and b-e
means and their differences, robot-robot collisions, corridor timeouts, the sd of consecutive test-reach
changes from epoch 100, best.pt's epoch and the wall time at which it was written. `ship_sS/` is
`lognav train --config configs/logmap-comb1.yaml --seed S` run from a fresh clone on this session's CPU.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def logmapmax_run(seed: int) -> Path:
    """`logmapmax`'s Intel draw of `seed` under the shipped recipe (session 27: 0-2, session 28: 3-5)."""
    folder = "session27-tanh-mean" if seed < 3 else "session28-test-size"
    return HERE.parent / folder / f"logmapmax-comb1_s{seed}"


def warp_table(s30, title: str, columns, seeds=range(6)) -> None:
    """Per seed of `seeds` where every column's run has its evaluation: b-d / corridor / b-e of each column
    ``(name, seed -> run folder)``, then their means; with two columns also the mean second-minus-first."""
    print(f"\n### {title}\n")
    print("| seed | " + " | ".join(f"{name} b-d / corridor / b-e" for name, _ in columns) + " |")
    print("|---|" + "---|" * len(columns))
    cells = []
    for seed in seeds:
        runs = [run(seed) for _, run in columns]
        if not all((r / "eval_sampled_50ep.json").exists() for r in runs):
            continue
        row = []
        for r in runs:
            ar, bd, be = s30.scores(json.loads((r / "eval_sampled_50ep.json").read_text()))
            row.append((bd, ar[3], be))
        cells.append(row)
        print(f"| {seed} | " + " | ".join(" / ".join(f"{v:.3f}" for v in c) for c in row) + " |")
    if not cells:
        return
    n = len(cells)
    means = [[sum(row[j][i] for row in cells) / n for i in range(3)] for j in range(len(columns))]
    print(f"| mean of {n} | " + " | ".join(" / ".join(f"{v:.3f}" for v in m) for m in means) + " |")
    if len(columns) == 2:
        diff = " / ".join(f"{means[1][i] - means[0][i]:+.3f}" for i in range(3))
        print(f"\nmean difference ({columns[1][0]} minus {columns[0][0]}), b-d / corridor / b-e: {diff}")


def main() -> None:
    spec = importlib.util.spec_from_file_location("s30", HERE.parent / "session30-batch" / "summarize.py")
    s30 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s30)
    print("### logmaplinear against the shipped recipe's Intel draws of the same seed\n")
    s30.comb1_table(HERE, "lin_s", "logmaplinear")
    warp_table(
        s30,
        "Three warps, same seeds (nearest and max: Intel draws; bilinear: this AMD EPYC)",
        [
            ("nearest (shipped logmap)", s30.shipped_run),
            ("max (logmapmax)", logmapmax_run),
            ("bilinear (logmaplinear)", lambda seed: HERE / f"lin_s{seed}"),
        ],
    )
    warp_table(
        s30,
        "Same CPU: the nearest and bilinear warps both trained on this AMD EPYC",
        [
            ("nearest (configs/logmap-comb1.yaml)", lambda seed: HERE / f"ship_s{seed}"),
            ("bilinear (logmaplinear)", lambda seed: HERE / f"lin_s{seed}"),
        ],
    )
    print("\n### The shipped config retrained on this AMD EPYC from a fresh clone, against the Intel draws\n")
    s30.comb1_table(HERE, "ship_s", "shipped recipe on AMD")


if __name__ == "__main__":
    main()
