"""Retrospective: which best.pt would the trainer keep with the paper's 20 test episodes instead of 10?

    python benchmarks/results/session28-test-size/reselect.py --json OUT.json RUN_DIR

The in-training test (`lognav.train.quick_eval.reach_rate`) runs `eval_episodes` episodes of each
`eval_scenarios` world (crowd, circle) with the mean action, seeds 1,000,000 + i, and the trainer keeps the
checkpoint with the highest pooled reach (ties to the later epoch). The test draws nothing from the
training streams, so a run trained with `eval_episodes: 20` takes the same steps and only its pick can
differ. For every `RUN/tested/epoch_*.pt` this runs the trainer's own test (`arrival_counts`, which
`reach_rate` pools) once with 20 episodes per scenario; the first 10 episodes must give the logged reach
(checked; a mismatch stops the script), the 20 give the new one. Prints both picks.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
from pathlib import Path

from lognav.policy.checkpoint import load_model
from lognav.train.quick_eval import arrival_counts

ROOT = Path(__file__).resolve().parents[3]
spec = importlib.util.spec_from_file_location("checkpoint_sweep", ROOT / "benchmarks" / "checkpoint_sweep.py")
checkpoint_sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(checkpoint_sweep)

SCENARIOS = ["crowd", "circle"]


def pooled(counts: dict[str, list[tuple[int, int]]], episodes: int) -> float:
    ok = sum(c[0] for rows in counts.values() for c in rows[:episodes])
    total = sum(c[1] for rows in counts.values() for c in rows[:episodes])
    return ok / total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--episodes", type=int, default=20)
    args = ap.parse_args()
    logged = {e: reach for e, (reach, _) in checkpoint_sweep.read_test_log(args.run).items()}
    rows = []
    for ck in sorted((args.run / "tested").glob("epoch_*.pt")):
        epoch = int(ck.stem.split("_")[1])
        counts = arrival_counts(load_model(ck)[0], SCENARIOS, args.episodes)
        r10, r20 = pooled(counts, 10), pooled(counts, args.episodes)
        if abs(r10 - logged[epoch]) > 1e-9:
            raise SystemExit(f"{ck}: 10-episode reach {r10} differs from the logged {logged[epoch]}")
        rows.append({"epoch": epoch, "reach10": r10, "reach20": r20, "counts": counts, "path": str(ck)})
        print(f"{args.run.name} epoch {epoch}: reach10 {r10:.3f} reach{args.episodes} {r20:.3f}", flush=True)
    old = max(reversed(rows), key=lambda r: r["reach10"])
    new = max(reversed(rows), key=lambda r: r["reach20"])
    print(
        f"{args.run.name}: pick with 10 episodes epoch {old['epoch']}, with {args.episodes} epoch {new['epoch']}"
    )
    args.json.write_text(json.dumps({"rows": rows, "old": old["epoch"], "new": new["epoch"]}, indent=1))


if __name__ == "__main__":
    main()
