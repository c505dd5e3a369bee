"""Training speed: a few epochs of a config, with the time split (simulation, encoding, inference, update)."""

from __future__ import annotations

import csv
import tempfile
from pathlib import Path

from lognav.train.config import load_config
from lognav.train.trainer import Trainer

DEFAULT_CONFIG = Path(__file__).resolve().parents[3] / "configs" / "logmap-comb1.yaml"


def bench_train(
    config: str | Path = DEFAULT_CONFIG, epochs: int = 3, workers: int | None = None, bf16: bool | None = None
) -> dict:
    """Train `epochs` epochs (no tests) in a temporary run dir; returns the means over epochs 2.. (1: warm-up)."""
    cfg = load_config(config, epochs=epochs, eval_episodes=0, workers=workers, bf16=bf16)
    with tempfile.TemporaryDirectory() as d:
        Trainer(cfg, d).train(progress=False)
        rows = list(csv.DictReader(open(Path(d) / "log.csv")))
    timed = rows[1:] or rows
    mean = {
        k: sum(float(r[k]) for r in timed) / len(timed)
        for k in ("samples_per_s", "t_collect", "t_update", "t_sim", "t_encode", "t_inference")
    }
    n = sum(int(r["samples"]) - (int(rows[i - 1]["samples"]) if i else 0) for i, r in enumerate(rows)) / len(
        rows
    )
    return {
        "config": cfg.name,
        "method": cfg.method,
        "workers": cfg.workers,
        "epochs": epochs,
        "bf16": cfg.bf16,
        "samples_per_epoch": n,
        "seconds_per_epoch": mean["t_collect"] + mean["t_update"],
        **mean,
    }


def format_bench(r: dict) -> str:
    coll = r["t_collect"]
    other = max(coll - r["t_sim"] - r["t_encode"] - r["t_inference"], 0.0)
    return (
        f"{r['config']} ({r['method']}, {r['workers']} workers{', bf16' if r['bf16'] else ''}): "
        f"{r['samples_per_s']:.0f} samples/s, "
        f"{r['seconds_per_epoch']:.2f} s/epoch ({r['samples_per_epoch']:.0f} samples)\n"
        f"  collect {coll:.2f} s per epoch, per worker: sim {r['t_sim']:.2f}, encode {r['t_encode']:.2f}, "
        f"inference {r['t_inference']:.2f}, other {other:.2f}\n"
        f"  update  {r['t_update']:.2f} s"
    )
