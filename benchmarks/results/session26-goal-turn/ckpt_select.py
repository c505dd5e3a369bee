"""Retrospective: would the encounter pairs in the in-training test have chosen another best.pt?

    python benchmarks/results/session26-goal-turn/ckpt_select.py RUN_DIR [RUN_DIR ...]

For each tested checkpoint of a run (`tested/epoch_*.pt`): its logged test reach (crowd + circle, 10 episodes
each, mean action) and its arrive rate on `encounter_probe.yaml` (35 pairs, mean action), combined as the
trainer would with the probe as a third test scenario: (2 reach + pairs) / 3. Ties go to the later epoch,
as the trainer's `>=` does. Prints the old and the new pick per run.
"""

from __future__ import annotations

import csv
import importlib.util
import sys
from pathlib import Path

from lognav.eval.controllers import make_controller
from lognav.eval.runner import run_episode
from lognav.sim.world import World

ROOT = Path(__file__).resolve().parents[3]
spec = importlib.util.spec_from_file_location("encounter_probe", ROOT / "benchmarks" / "encounter_probe.py")
probe = importlib.util.module_from_spec(spec)
spec.loader.exec_module(probe)


def pairs_arrive(checkpoint: Path) -> float:
    scenario, _ = probe.encounter_scenario()
    rec, _ = run_episode(
        World(scenario, seed=0), make_controller(str(checkpoint), deterministic=True), seed=0
    )
    return float(rec.arrived.mean())


def main() -> None:
    print("| run | old pick (epoch, reach, pairs) | new pick (epoch, reach, pairs) |")
    print("|---|---|---|")
    for run in map(Path, sys.argv[1:]):
        with open(run / "log.csv", newline="") as f:
            reach = {
                int(r["epoch"]): float(r["ReachRate"])
                for r in csv.DictReader(f)
                if r["ReachRate"] not in ("", "nan")
            }
        rows = []
        for ck in sorted((run / "tested").glob("epoch_*.pt")):
            e = int(ck.stem.split("_")[1])
            p = pairs_arrive(ck)
            rows.append((e, reach[e], p, (2 * reach[e] + p) / 3))
        old = max(reversed(rows), key=lambda r: r[1])
        new = max(reversed(rows), key=lambda r: r[3])
        fmt = lambda r: f"{r[0]}, {r[1]:.3f}, {r[2]:.3f}"  # noqa: E731
        print(f"| {run.name} | {fmt(old)} | {fmt(new)} |", flush=True)


if __name__ == "__main__":
    main()
