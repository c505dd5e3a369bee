"""Retrospective: would the encounter pairs in the in-training test have chosen another best.pt?

    python benchmarks/results/session26-goal-turn/ckpt_select.py RUN_DIR [RUN_DIR ...]
    python benchmarks/results/session26-goal-turn/ckpt_select.py --json picks.json RUN_DIR   # session 27

For each tested checkpoint of a run (`tested/epoch_*.pt`): its logged test reach (crowd + circle, 10 episodes
each, mean action) and its arrive rate on `encounter_probe.yaml` (35 pairs, mean action), combined as the
trainer would with the probe as a third test scenario: (2 reach + pairs) / 3. Ties go to the later epoch,
as the trainer's `>=` does. Prints the old and the new pick per run.
"""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

from lognav.eval.controllers import make_controller
from lognav.eval.runner import run_episode
from lognav.sim.world import World

ROOT = Path(__file__).resolve().parents[3]
spec = importlib.util.spec_from_file_location("encounter_probe", ROOT / "benchmarks" / "encounter_probe.py")
probe = importlib.util.module_from_spec(spec)
spec.loader.exec_module(probe)
spec = importlib.util.spec_from_file_location("checkpoint_sweep", ROOT / "benchmarks" / "checkpoint_sweep.py")
sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sweep)


def pairs_arrive(checkpoint: Path) -> float:
    scenario, _ = probe.encounter_scenario()
    rec, _ = run_episode(
        World(scenario, seed=0), make_controller(str(checkpoint), deterministic=True), seed=0
    )
    return float(rec.arrived.mean())


def picks(run: Path) -> dict:
    """`rows` `[epoch, reach, pairs arrive, combined, checkpoint path]` per tested checkpoint, and the
    `old` (test reach alone) and `new` (combined) picks among them."""
    reach = {e: r for e, (r, _) in sweep.read_test_log(run).items()}
    rows = []
    for ck in sorted((run / "tested").glob("epoch_*.pt")):
        e = int(ck.stem.split("_")[1])
        p = pairs_arrive(ck)
        rows.append((e, reach[e], p, (2 * reach[e] + p) / 3, str(ck)))
    return {
        "rows": rows,
        "old": max(reversed(rows), key=lambda r: r[1]),
        "new": max(reversed(rows), key=lambda r: r[3]),
    }


def main() -> None:
    args = sys.argv[1:]
    out = None
    if args[:1] == ["--json"]:  # session 27: `--json FILE RUN_DIR` writes that run's picks
        out, args = Path(args[1]), args[2:]
    print("| run | old pick (epoch, reach, pairs) | new pick (epoch, reach, pairs) |")
    print("|---|---|---|")
    for run in map(Path, args):
        d = picks(run)
        fmt = lambda r: f"{r[0]}, {r[1]:.3f}, {r[2]:.3f}"  # noqa: E731
        print(f"| {run.name} | {fmt(d['old'])} | {fmt(d['new'])} |", flush=True)
        if out is not None:
            out.write_text(json.dumps(d, indent=1))


if __name__ == "__main__":
    main()
