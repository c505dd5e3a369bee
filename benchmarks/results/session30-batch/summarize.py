"""Session 30's tables: trial 1 (batch2, Comb1) and trial 2 (Comb2's learning-rate step at epoch 120).

    python benchmarks/results/session30-batch/summarize.py

Each `batch2_sS/` holds the run's config, log.csv and `eval_sampled_50ep.json` (Table II's protocol: 50
episodes, sampled actions, on circle1 / circle2 / cross / corridor). The comparison runs are
`../session22-crowd12/crowd12-comb1_sS/` (Intel draws; this session ran on an AMD EPYC, so not pairs).
Besides Ar it prints, per run, the sd of the differences between consecutive logged test reaches (epochs
100-250, the in-training test every 20 epochs), the wall time at which best.pt was written (the trainer's
rule: highest test reach, ties to the later epoch) and the run's total wall time, from log.csv.

Trial 2: `comb2_sS/` (configs/logmap-comb2.yaml) and `step120_sS/` (the same run copied at epoch 60 with
`lr_step_epoch: 120`), both trained on this session's CPU, each with `eval_sampled_50ep.json` on env_a_crowd
and env_a_narrow; Env. a pools the two (arrived robots over robot-episodes).
"""

from __future__ import annotations

import csv
import json
import statistics
from pathlib import Path

HERE = Path(__file__).resolve().parent
SHIPPED = HERE.parent / "session22-crowd12"


def shipped_run(seed: int) -> Path:
    """The shipped Comb1 recipe's Intel draw of `seed`: session 22 (seeds 0-3) or session 23 (4-5)."""
    folder = SHIPPED if seed < 4 else HERE.parent / "session23-crowd12-confirm"
    return folder / f"crowd12-comb1_s{seed}"


SCEN = ("circle1", "circle2", "cross", "corridor")


def log_stats(log: Path) -> tuple[float, int, float, float]:
    """From a run's log.csv: the sd of the changes between consecutive test reaches from epoch 100, best.pt's
    epoch (highest reach, ties to the later epoch), the wall time (s) when it was written, the run's wall time (s)."""
    rows = list(csv.DictReader(log.open()))
    tested = [
        (int(r["epoch"]), float(r["ReachRate"]), float(r["wall_time"]))
        for r in rows
        if r["ReachRate"] != "nan"
    ]
    late = [reach for epoch, reach, _ in tested if epoch >= 100]
    sd = statistics.stdev(b - a for a, b in zip(late, late[1:], strict=False))
    best = max(tested, key=lambda t: (t[1], t[0]))
    return sd, best[0], best[2], float(rows[-1]["wall_time"])


def scores(d: dict) -> tuple[list[float], float, float]:
    ar = [d[s]["Ar"] for s in SCEN]
    return ar, sum(ar[:3]) / 3, sum(ar) / 4


def env_a(d: dict) -> tuple[float, float, float]:
    """(pooled Env. a Ar, crowd Ar, narrow Ar) from one evaluation JSON."""
    arrived = sum(d[s]["n_arrived"] for s in ("env_a_crowd", "env_a_narrow"))
    total = sum(d[s]["n_robot_episodes"] for s in ("env_a_crowd", "env_a_narrow"))
    return arrived / total, d["env_a_crowd"]["Ar"], d["env_a_narrow"]["Ar"]


def trial2() -> None:
    print(
        "\n### Trial 2: Comb2, learning-rate step at epoch 60 (shipped) or 120, pairs sharing epochs 0-60\n"
    )
    cols = ["seed", "step", "Env. a", "crowd", "narrow", "narrow static / robot coll.", "narrow timeouts"]
    print("| " + " | ".join([*cols, "best epoch", "paired"]) + " |")
    print("|---|---|---|---|---|---|---|---|---|")
    gains = []
    for seed in range(6):
        runs = {60: HERE / f"comb2_s{seed}", 120: HERE / f"step120_s{seed}"}
        if not all((r / "eval_sampled_50ep.json").exists() for r in runs.values()):
            continue
        evals = {step: json.loads((r / "eval_sampled_50ep.json").read_text()) for step, r in runs.items()}
        gains.append(env_a(evals[120])[0] - env_a(evals[60])[0])
        for step, d in evals.items():
            a, crowd, narrow = env_a(d)
            n = d["env_a_narrow"]
            paired = f"{gains[-1]:+.3f}" if step == 120 else "-"
            print(
                f"| {seed} | {step} | {a:.3f} | {crowd:.3f} | {narrow:.3f} | {n['collision_static']:.3f} / "
                f"{n['collision_robot']:.3f} | {n['timeout']:.3f} | {log_stats(runs[step] / 'log.csv')[1]} | {paired} |"
            )
    if gains:
        print(f"\nmean paired Env. a change over {len(gains)} seed(s): {sum(gains) / len(gains):+.3f}")


def comb1_table(
    folder: Path,
    prefix: str,
    label: str,
    base_run=shipped_run,
    base_label: str = "shipped recipe s{seed} (Intel)",
    base_name: str = "Intel draws",
    seeds=range(6),
) -> tuple[list[float], list[float]]:
    """Print the Comb1 table: each `folder/<prefix><seed>/` run beside `base_run(seed)` (by default the
    shipped recipe's Intel draw of the same seed, session 22), with the differences' means, for each of
    `seeds` that has its evaluation. Sessions 31-34's summarize.py call it too (sessions 33-34 with same-CPU
    pairs). Returns the paired b-d and b-e changes, per seed."""
    cols = [
        "run",
        *SCEN,
        "b-d",
        "b-e",
        "b-d difference",
        "b-e difference",
        "robot coll. b / c / d / e",
        "corridor timeouts",
    ]
    cols += ["test-reach step sd", "best epoch", "best at (min)", "wall (min)"]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    gains_bd, gains_be = [], []
    for seed in seeds:
        run, base = folder / f"{prefix}{seed}", base_run(seed)
        if not (run / "eval_sampled_50ep.json").exists():
            continue
        _, bd0, be0 = scores(json.loads((base / "eval_sampled_50ep.json").read_text()))
        for row_label, src in ((base_label.format(seed=seed), base), (f"{label} s{seed}", run)):
            d = json.loads((src / "eval_sampled_50ep.json").read_text())
            ar, bd, be = scores(d)
            diff = " - | - |"
            if src == run:
                gains_bd.append(bd - bd0)
                gains_be.append(be - be0)
                diff = f" {bd - bd0:+.3f} | {be - be0:+.3f} |"
            sd, best, best_t, wall = log_stats(src / "log.csv")
            robot = " / ".join(f"{d[s]['collision_robot']:.3f}" for s in SCEN)
            print(
                f"| {row_label} | "
                + " | ".join(f"{a:.3f}" for a in ar)
                + f" | {bd:.3f} | {be:.3f} |{diff} {robot} | "
                f"{d['corridor']['timeout']:.3f} | {sd:.3f} | {best} | {best_t / 60:.1f} | {wall / 60:.1f} |"
            )
    if gains_be:
        n = len(gains_be)
        print(
            f"\nmean difference against the {base_name} over {n} seed(s): "
            f"b-d {sum(gains_bd) / n:+.3f}, b-e {sum(gains_be) / n:+.3f}"
        )
    return gains_bd, gains_be


def main() -> None:
    comb1_table(HERE, "batch2_s", "batch2")
    trial2()


if __name__ == "__main__":
    main()
