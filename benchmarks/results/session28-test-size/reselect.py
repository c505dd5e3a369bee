"""Retrospective: which best.pt would the trainer keep with the paper's 20 test episodes instead of 10?

    python benchmarks/results/session28-test-size/reselect.py --json OUT.json RUN_DIR

The in-training test (`lognav.train.quick_eval.reach_rate`) runs `eval_episodes` episodes of each
`eval_scenarios` world (crowd, circle) with the mean action, seeds 1,000,000 + i, and the trainer keeps the
checkpoint with the highest pooled reach (ties to the later epoch). The test draws nothing from the
training streams, so a run trained with `eval_episodes: 20` takes the same steps and only its pick can
differ. For every `RUN/tested/epoch_*.pt` this runs 20 episodes per scenario once and counts
robot-episodes arrived without collision per episode; the first 10 episodes must give the logged reach
(checked; a mismatch stops the script), the 20 give the new one. Prints both picks.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

from lognav.eval.controllers import LearnedController
from lognav.eval.runner import evaluate
from lognav.policy.checkpoint import load_policy
from lognav.train.quick_eval import EVAL_SEED_BASE

SCENARIOS = ("crowd", "circle")


def episode_counts(checkpoint: Path, episodes: int) -> dict[str, list[list[int]]]:
    """`{scenario: [[arrived without collision, robots] per episode]}` of the in-training test."""
    ctrl = LearnedController(load_policy(checkpoint), "training-test", deterministic=True)
    out = {}
    for name in SCENARIOS:
        res = evaluate(ctrl, name, episodes, EVAL_SEED_BASE, progress=False, keep_first_trails=False)
        out[name] = [[int((r.arrived & ~r.collided).sum()), int(r.arrived.size)] for r in res.records]
    return out


def pooled(counts: dict[str, list[list[int]]], episodes: int) -> float:
    ok = sum(c[0] for rows in counts.values() for c in rows[:episodes])
    total = sum(c[1] for rows in counts.values() for c in rows[:episodes])
    return ok / total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--episodes", type=int, default=20)
    args = ap.parse_args()
    with open(args.run / "log.csv", newline="") as f:
        logged = {
            int(r["epoch"]): float(r["ReachRate"])
            for r in csv.DictReader(f)
            if r["ReachRate"] not in ("", "nan")
        }
    rows = []
    for ck in sorted((args.run / "tested").glob("epoch_*.pt")):
        epoch = int(ck.stem.split("_")[1])
        counts = episode_counts(ck, args.episodes)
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
