"""Per-checkpoint arrival counts of a run's tested checkpoints on other in-training test worlds.

    python benchmarks/results/session29-selection/validation_counts.py --json OUT.json --scenario \
        crowd_walls12 RUN_DIR

For every `RUN/tested/epoch_*.pt` this runs the trainer's own test (`lognav.train.quick_eval.arrival_counts`:
mean action, seeds 1,000,000 + i) with `--episodes` episodes of each `--scenario`, and writes the counts.
Session 28's `reselect.py` JSONs hold the same counts for crowd and circle (20 episodes), so any pooled
selection test over these worlds can be re-scored offline (`picks.py`).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from lognav.policy.checkpoint import load_model
from lognav.train.quick_eval import arrival_counts


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--scenario", nargs="+", required=True)
    ap.add_argument("--episodes", type=int, default=10)
    args = ap.parse_args()
    rows = []
    for ck in sorted((args.run / "tested").glob("epoch_*.pt")):
        epoch = int(ck.stem.split("_")[1])
        counts = arrival_counts(load_model(ck)[0], args.scenario, args.episodes)
        reach = {s: sum(c[0] for c in v) / sum(c[1] for c in v) for s, v in counts.items()}
        rows.append({"epoch": epoch, "counts": counts, "reach": reach, "path": str(ck)})
        print(
            f"{args.run.name} epoch {epoch}: " + " ".join(f"{s} {r:.3f}" for s, r in reach.items()),
            flush=True,
        )
    args.json.write_text(json.dumps({"rows": rows, "episodes": args.episodes}, indent=1))


if __name__ == "__main__":
    main()
