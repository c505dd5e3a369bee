"""Session 31's table: the `logmaplinear` trial (Comb1) beside the shipped recipe's Intel draws.

    python benchmarks/results/session31-linear/summarize.py

Each `lin_sS/` holds the run's config, log.csv and `eval_sampled_50ep.json` (Table II's protocol: 50
episodes, sampled actions, on circle1 / circle2 / cross / corridor). The comparison runs are
`../session22-crowd12/crowd12-comb1_sS/` (Intel draws; this session ran on an AMD EPYC, so not pairs). The
table is session 30's (`../session30-batch/summarize.py`, `comb1_table`): Ar per environment, b-d and b-e
means and their differences, robot-robot collisions, corridor timeouts, the sd of consecutive test-reach
changes from epoch 100, best.pt's epoch and the wall time at which it was written.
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


def three_warps(s30) -> None:
    """Per seed: b-d, corridor and b-e of the nearest (shipped), max and bilinear warps, and the means."""
    print("\n### Three warps, same seeds (nearest and max: Intel; bilinear: this AMD EPYC)\n")
    names = ("nearest (shipped logmap)", "max (logmapmax)", "bilinear (logmaplinear)")
    print("| seed | " + " | ".join(f"{n} b-d / corridor / b-e" for n in names) + " |")
    print("|---|---|---|---|")
    sums = {n: [0.0, 0.0, 0.0] for n in names}
    count = 0
    for seed in range(6):
        runs = (s30.shipped_run(seed), logmapmax_run(seed), HERE / f"lin_s{seed}")
        if not all((r / "eval_sampled_50ep.json").exists() for r in runs):
            continue
        count += 1
        row = []
        for name, run in zip(names, runs, strict=True):
            ar, bd, be = s30.scores(json.loads((run / "eval_sampled_50ep.json").read_text()))
            for i, v in enumerate((bd, ar[3], be)):
                sums[name][i] += v
            row.append(f"{bd:.3f} / {ar[3]:.3f} / {be:.3f}")
        print(f"| {seed} | " + " | ".join(row) + " |")
    if count:
        means = " | ".join(" / ".join(f"{v / count:.3f}" for v in sums[n]) for n in names)
        print(f"| mean of {count} | {means} |")


def main() -> None:
    spec = importlib.util.spec_from_file_location("s30", HERE.parent / "session30-batch" / "summarize.py")
    s30 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s30)
    s30.comb1_table(HERE, "lin_s", "logmaplinear")
    three_warps(s30)


if __name__ == "__main__":
    main()
