"""Session 36's tables: Comb1's walled crowd with 16 robots instead of 12 (`crowd_walls16`), on an AMD EPYC.

    python benchmarks/results/session36-crowd16/summarize.py > benchmarks/results/session36-crowd16/summary.md

Each `crowd16_sS/` (`crowd16-comb1.yaml`: the shipped Comb1 log-map config with `crowd_walls16.yaml` in its
two crowd worlds) holds the run's config, log.csv, pretrain.csv and `eval_sampled_50ep.json` (Table II's
protocol: 50 episodes, sampled actions, on circle1 / circle2 / cross / corridor). Each pairs with the
shipped config's default-kernel draw of the same seed on this CPU type (session 34's `ship_run`). The rule
is `rules.md`; its verdict and tables are session 35's functions with this folder, prefix and b-d floor.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

HERE = Path(__file__).resolve().parent
PREFIX = "crowd16_s"
BD_FLOOR = -0.03  # rules.md: "mean paired b-d gain >= -0.03"


def session35():
    """Session 35's summarize.py: its pairing, mechanism table and verdict, and the older sessions' helpers."""
    spec = importlib.util.spec_from_file_location("s35", HERE.parent / "session35-margin" / "summarize.py")
    s35 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s35)
    return s35


def main() -> None:
    s35 = session35()
    s34 = s35.session34()
    s33 = s34.session33()
    s32 = s33.session32()
    s30 = s32.load("session30-batch", "s30")

    def ship_run(seed: int) -> Path:
        return s34.ship_run(seed, s33)

    print("### crowd_walls16 against the shipped config's draw of the same seed on this AMD EPYC\n")
    s30.comb1_table(
        HERE,
        PREFIX,
        "crowd16",
        base_run=ship_run,
        base_label="shipped s{seed} (AMD)",
        base_name="pairs",
        seeds=s35.SEEDS,
    )
    rows = s35.pairs(ship_run, HERE, PREFIX)
    s35.mechanism_table(s30, rows, "crowd16")
    s32.training_table(
        [(f"shipped AMD s{seed}", ship_run(seed)) for seed, _, _ in rows]
        + [(f"crowd16 AMD s{seed}", HERE / f"{PREFIX}{seed}") for seed, _, _ in rows]
    )
    s35.verdict(s30, rows, "crowd16", BD_FLOOR)


if __name__ == "__main__":
    main()
