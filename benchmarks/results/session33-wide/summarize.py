"""Session 33's tables: the Comb1 log map with twice the conv widths, (16, 32, 64), on an AMD EPYC.

    python benchmarks/results/session33-wide/summarize.py > benchmarks/results/session33-wide/summary.md

Each `wide_sS/` holds the run's config, log.csv, pretrain.csv and `eval_sampled_50ep.json` (Table II's
protocol: 50 episodes, sampled actions, on circle1 / circle2 / cross / corridor). The pairs are session 31's
draws of the shipped config on the same CPU type (`../session31-linear/ship_sS/`), the AMD baseline that
session 32 fixed; the Intel draws (session 22) are shown for reference only. The rule is `rules.md`.
`ship_s4/` is the shipped config's seed 4 from a fresh clone on this CPU, a fifth AMD baseline draw.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

HERE = Path(__file__).resolve().parent
AMD_BASELINE = HERE.parent / "session31-linear"


def amd_ship(seed: int) -> Path:
    """The shipped config's draw of `seed` on this CPU type: session 31's (seeds 0-3) or this session's (4)."""
    return (HERE if seed == 4 else AMD_BASELINE) / f"ship_s{seed}"


def session32():
    """Session 32's summarize.py, whose `load` brings in sessions 30 and 31's and whose `training_table` we use."""
    spec = importlib.util.spec_from_file_location("s32", HERE.parent / "session32-isa" / "summarize.py")
    s32 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s32)
    return s32


def verdict(gains_bd: list[float], gains_be: list[float]) -> None:
    """The rule of rules.md over seeds 0-3 (their paired changes from `comb1_table`, in seed order)."""
    if not gains_be:
        return
    n = len(gains_be)
    mean_be, mean_bd, up = sum(gains_be) / n, sum(gains_bd) / n, sum(g > 0 for g in gains_be)
    if mean_be >= 0.06 and up >= 3 and mean_bd >= 0:
        word = "wider helps"
    elif mean_be <= 0.02:
        word = "no help"
    else:
        word = "undecided"
    print(
        f"\nrule (rules.md) over {n} seed(s): mean paired b-e {mean_be:+.3f} (up in {up}), "
        f"b-d {mean_bd:+.3f}: **{word}**"
    )


def main() -> None:
    s32 = session32()
    s30, s31 = s32.load("session30-batch", "s30"), s32.load("session31-linear", "s31")
    print(
        "### (16, 32, 64) against the shipped config's draw of the same seed on this AMD EPYC (session 31)\n"
    )
    gains_bd, gains_be = s30.comb1_table(
        HERE,
        "wide_s",
        "(16, 32, 64)",
        base_run=amd_ship,
        base_label="(8, 16, 32) s{seed} (AMD)",
        base_name="pairs",
    )
    s31.warp_table(
        s30,
        "Per seed: (8, 16, 32) on the Intel Xeon (reference), (8, 16, 32) and (16, 32, 64) on this AMD EPYC",
        [
            ("(8, 16, 32) Intel", s30.shipped_run),
            ("(8, 16, 32) AMD", amd_ship),
            ("(16, 32, 64) AMD", lambda seed: HERE / f"wide_s{seed}"),
        ],
    )
    s32.training_table(
        [(f"(8, 16, 32) AMD s{seed}", amd_ship(seed)) for seed in range(5)]
        + [(f"(16, 32, 64) AMD s{seed}", HERE / f"wide_s{seed}") for seed in range(5)]
    )
    verdict(gains_bd[:4], gains_be[:4])  # the rule is over seeds 0-3 (all present); seed 4 is an observation
    s31.warp_table(
        s30,
        "The shipped config (8, 16, 32) on both CPU types (AMD: session 31's seeds 0-3, this session's seed 4)",
        [
            ("Intel Xeon", s30.shipped_run),
            ("AMD EPYC", amd_ship),
        ],
    )


if __name__ == "__main__":
    main()
