"""Re-run the in-training test on every tested checkpoint of some runs, and choose best.pt by other scenarios.

The in-training test (`lognav.train.quick_eval.reach_rate`: 10 episodes per scenario, seeds 1,000,000 + i,
the mean policy) is a pure function of the checkpoint, so re-running it on `RUN/tested/epoch_*.pt`
reproduces the logged ReachRate and tells which checkpoint a training with other `eval_scenarios` would
have kept (ties: the later epoch, as the trainer's `>=`). Scenarios are pooled over robot-episodes, as
`reach_rate` does.

Usage:
  python reselect.py probe.json --scenario crowd circle crowd_walls --runs RUN...   # evaluate, cached in probe.json
  python reselect.py probe.json --choose crowd_walls circle --runs RUN...           # logged and new choice per run
"""

import argparse
import csv
import json
import time
from pathlib import Path

from lognav.scenarios.schema import load_scenario


def best_epoch(reach: dict[str, float]) -> str:
    """The `epoch_NNNN` with the highest reach; ties go to the later epoch (the trainer's `>=`)."""
    return max(reach, key=lambda e: (round(reach[e], 9), e))


def evaluate(cache: Path, scenarios: list[str], runs: list[str]) -> None:
    import torch

    from lognav.policy.checkpoint import load_model
    from lognav.train.quick_eval import reach_rate

    torch.set_num_threads(1)
    res = json.loads(cache.read_text()) if cache.exists() else {}
    for scen in scenarios:
        for run in runs:
            for c in sorted(Path(run, "tested").glob("epoch_*.pt")):
                key = f"{run}|{c.stem}|{scen}"
                if key in res:
                    continue
                t = time.time()
                model, _ = load_model(c)
                model.eval()
                res[key] = reach_rate(model, [scen], 10)
                print(key, round(res[key], 3), f"{time.time() - t:.1f}s", flush=True)
                tmp = cache.with_suffix(".tmp")
                tmp.write_text(json.dumps(res, indent=1))
                tmp.replace(cache)


def choose(cache: Path, scenarios: list[str], runs: list[str]) -> None:
    """Print per run: the epoch best.pt holds (from the logged test reach) and the one `scenarios` pick."""
    res = json.loads(cache.read_text())
    robots = {s: load_scenario(s).robots.n_robots for s in scenarios}
    for run in runs:
        with open(Path(run, "log.csv"), newline="") as f:
            logged = {
                f"epoch_{int(r['epoch']):04d}": float(r["ReachRate"])
                for r in csv.DictReader(f)
                if r["ReachRate"] not in ("", "nan")
            }
        pooled = {
            e: sum(res[f"{run}|{e}|{s}"] * robots[s] for s in scenarios) / sum(robots.values())
            for e in logged
        }
        print(run, best_epoch(logged), best_epoch(pooled))


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cache", type=Path)
    p.add_argument("--scenario", nargs="+")
    p.add_argument("--choose", nargs="+")
    p.add_argument("--runs", nargs="+", required=True)
    a = p.parse_args()
    if a.scenario:
        evaluate(a.cache, a.scenario, a.runs)
    if a.choose:
        choose(a.cache, a.choose, a.runs)
