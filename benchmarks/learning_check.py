#!/usr/bin/env python3
"""Learning check for the trainer: a log-map policy trained from scratch on a small crowd scenario.

Trains until the test reach rate (20 episodes, deterministic policy) reaches --target or --epochs pass,
printing the curve; resumable (run it again with the same --out to continue). Writes curve.png.

    .venv/bin/python benchmarks/learning_check.py [--out runs/learning-check] [--epochs 300] [--target 0.8]
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

from lognav.train.config import validate_config
from lognav.train.trainer import Trainer

HERE = Path(__file__).resolve().parent
SCENARIO = str(HERE / "scenarios" / "crowd_small.yaml")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="runs/learning-check")
    ap.add_argument("--epochs", type=int, default=300)
    ap.add_argument("--target", type=float, default=0.8)
    ap.add_argument("--eval-every", type=int, default=10)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--bf16", action="store_true", help="bfloat16 autocast in the update")
    args = ap.parse_args()
    out = Path(args.out)
    if (out / "latest.pt").exists():
        trainer = Trainer.resume(out, epochs=args.epochs, workers=args.workers)
    else:
        cfg = validate_config(
            {
                "name": "learning-check",
                "method": "logmap",
                "scenarios": [{"scenario": SCENARIO, "worlds": 4}],
                "epochs": args.epochs,
                "eval_every": args.eval_every,
                "eval_episodes": 20,
                "workers": args.workers,
                "bf16": args.bf16,
            }
        )
        trainer = Trainer(cfg, out)
    while trainer.epoch < args.epochs:
        stop = min(args.epochs, (trainer.epoch // args.eval_every + 1) * args.eval_every)
        trainer.train(epochs=stop)
        if math.isfinite(trainer.last_reach) and trainer.last_reach >= args.target:
            break
    rows = [r for r in csv.DictReader(open(out / "log.csv")) if r["ReachRate"] not in ("", "nan")]
    print("epoch  samples  wall_s  test_reach")
    for r in rows:
        print(
            f"{int(r['epoch']):5d} {int(r['samples']):8d} {float(r['wall_time']):7.0f}  {float(r['ReachRate']):.3f}"
        )
    _plot(out)


def _plot(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = list(csv.DictReader(open(out / "log.csv")))
    ep = [int(r["epoch"]) for r in rows]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.2))
    a.plot(ep, [float(r["EpRet"]) for r in rows], lw=0.8)
    a.set(xlabel="epoch", ylabel="EpRet")
    t = [(int(r["epoch"]), float(r["ReachRate"])) for r in rows if r["ReachRate"] not in ("", "nan")]
    b.plot([x for x, _ in t], [y for _, y in t], marker="o", label="test (20 episodes)")
    b.plot(
        ep,
        [float(r["TrainReach"]) if r["TrainReach"] not in ("", "nan") else math.nan for r in rows],
        lw=0.6,
        alpha=0.6,
        label="training episodes",
    )
    b.set(xlabel="epoch", ylabel="reach rate", ylim=(0, 1))
    b.legend()
    fig.tight_layout()
    fig.savefig(out / "curve.png", dpi=100)


if __name__ == "__main__":
    main()
