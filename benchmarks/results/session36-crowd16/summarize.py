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


def main() -> None:
    spec = importlib.util.spec_from_file_location("s35", HERE.parent / "session35-margin" / "summarize.py")
    s35 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s35)
    s35.report("crowd_walls16", HERE, PREFIX, "crowd16", "crowd16", "crowd16", BD_FLOOR)


if __name__ == "__main__":
    main()
