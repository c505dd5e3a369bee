"""Session 37's tables: Comb1's log map with a per-state log-std (`std_mode: state`), on an AMD EPYC.

    python benchmarks/results/session37-state-std/summarize.py > benchmarks/results/session37-state-std/summary.md

Each `statestd_sS/` (`statestd-comb1.yaml`: the shipped Comb1 log-map config with `std_mode: state`) holds
the run's config, log.csv, pretrain.csv and `eval_sampled_50ep.json` (Table II's protocol: 50 episodes,
sampled actions, on circle1 / circle2 / cross / corridor), and where it was run `eval_mean_50ep.json` (the
same episodes with the mean action). Each pairs with the shipped config's default-kernel draw of the same
seed on this CPU type (session 34's `ship_run`). The rule is `rules.md`; its verdict and first tables are
session 35's `report` with this folder, prefix and b-d floor; the last table is this trial's own.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
PREFIX = "statestd_s"
BD_FLOOR = -0.03  # rules.md: "mean paired b-d gain >= -0.03"


def session35():
    """Session 35's summarize.py, whose `report` prints the paired tables and the verdict."""
    spec = importlib.util.spec_from_file_location("s35", HERE.parent / "session35-margin" / "summarize.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def noise_table(s30) -> None:
    """Each trial draw's Ar with sampled actions (Table II) and with the mean action, per environment
    (`s30`: session 30's summarize.py, whose SCEN and scores read an evaluation)."""
    runs = sorted(p for p in HERE.glob(f"{PREFIX}*") if (p / "eval_mean_50ep.json").exists())
    if not runs:
        return
    print("\n### What the per-state noise does: sampled -> mean action, Ar per environment\n")
    print("| run | " + " | ".join(s30.SCEN) + " | b-e |")
    print("|---|" + "---|" * (len(s30.SCEN) + 1))
    for run in runs:
        sampled, mean = (
            json.loads((run / f).read_text()) for f in ("eval_sampled_50ep.json", "eval_mean_50ep.json")
        )
        cells = [f"{sampled[s]['Ar']:.3f} -> {mean[s]['Ar']:.3f}" for s in s30.SCEN]
        be = [s30.scores(d)[2] for d in (sampled, mean)]
        print(f"| {run.name} | " + " | ".join(cells) + f" | {be[0]:.3f} -> {be[1]:.3f} |")


def main() -> None:
    s35 = session35()
    s35.report("std_mode state", HERE, PREFIX, "state std", "statestd", "the per-state log-std", BD_FLOOR)
    noise_table(s35.session34().session33().session32().load("session30-batch", "s30"))


if __name__ == "__main__":
    main()
