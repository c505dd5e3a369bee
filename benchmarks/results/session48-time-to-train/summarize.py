"""Session 48: time to train on the shipped logmap-comb1 run; session 46's seed-4 Comb2 pair, finished.

    cd benchmarks/results/session48-time-to-train && python summarize.py > summary.md

Reads committed files only: `sweep_mean/` and `sweep_sampled/` (`benchmarks/checkpoint_sweep.py`'s per-checkpoint
JSON: circle2, 50 episodes, seeds 0-49; `*.seed1000*.json`: the re-score on seeds 1000-1049), the swept run's
`logmap_comb1_run/` (config, log.csv, pretrain.csv: the shipped card's own training, equal to
models/logmap-comb1.csv on the day), `resumed_500/log.csv` (its copy resumed to 500 epochs), `comb2_paper_s4/`
and session 46's folders for the Comb2 pairs. The rule is `rules.md`.
"""

from __future__ import annotations

import importlib.util
import json
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
S46 = HERE.parent / "session46-comb2-paper"
THRESHOLD = 0.9  # DESIGN section 7: circle2 Ar >= 0.9
CONFIRM_SEED = 1000
N_TESTED = 13  # tested checkpoints of a 250-epoch run (every 20 epochs and the last)
BUDGET_MIN = 60.0  # ... within 1 hour on 2 CPU cores (the checkpoint's wall_time, warm start included)


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


sweep_mod = _load("checkpoint_sweep", ROOT / "benchmarks" / "checkpoint_sweep.py")
sys.path.insert(0, str(S46.parent))
s46 = _load("s46_summarize", S46 / "summarize.py")
from paired_trial import log_rows  # noqa: E402


def training_log() -> dict[int, dict]:
    """The resumed copy's log by epoch: its epochs 1-250 are the shipped run's rows (checked in `main`)."""
    return {int(r["epoch"]): r for r in log_rows(HERE / "resumed_500")}


def sweep_rows(folder: Path, suffix: str) -> list[dict]:
    """One row per swept checkpoint: epoch, training minutes, test reach and circle2's Ar, timeout and
    robot contact over seeds 0-49."""
    log, rows = training_log(), []
    for p in sorted(folder.glob(f"epoch_????{suffix}.json")):
        epoch = int(p.name[6:10])
        m = json.loads(p.read_text())["circle2"]
        rows.append(
            {
                "epoch": epoch,
                "wall_min": float(log[epoch]["wall_time"]) / 60,
                "test_reach": float(log[epoch]["ReachRate"]),
                "circle2_Ar": m["Ar"],
                "timeout": m["timeout"],
                "robot": m["collision_robot"],
            }
        )
    return rows


def report(title: str, folder: Path, suffix: str) -> None:
    rows = sweep_rows(folder, suffix)
    if not rows:
        print(f"\n## {title}\n\nnot swept\n")
        return
    if len(rows) < N_TESTED:
        title += f": {len(rows)} of the shipped run's {N_TESTED} checkpoints (the session's time ran out)"

    tests = [
        (float(r["ReachRate"]), e) for e, r in training_log().items() if r["ReachRate"] not in ("", "nan")
    ]

    def best(upto: int) -> int:  # best.pt of the run stopped at `upto` (ties: the later, as Trainer keeps)
        return max(t for t in tests if t[1] <= upto)[1]

    marks = {best(250): " (best.pt, shipped)"}
    if max(r["epoch"] for r in rows) > 250:
        marks[best(500)] = " (best.pt at 500)"
    print(f"\n## {title}\n")
    print("| epoch | training (min) | in-training test reach | circle2 Ar | timeout | robot contact |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        mark = marks.get(r["epoch"], "")
        print(
            f"| {r['epoch']}{mark} | {r['wall_min']:.1f} | {r['test_reach']:.3f} | {r['circle2_Ar']:.3f} "
            f"| {r['timeout']:.3f} | {r['robot']:.3f} |"
        )
    peak = max(rows, key=lambda r: r["circle2_Ar"])
    print(
        f"\nPeak: epoch {peak['epoch']}, circle2 {peak['circle2_Ar']:.3f} after {peak['wall_min']:.1f} min."
    )
    first = sweep_mod.first_reaching([r for r in rows if r["wall_min"] <= BUDGET_MIN], "circle2", THRESHOLD)
    if first is None:
        print(f"No checkpoint reaches circle2 >= {THRESHOLD} over seeds 0-49: **not met**.")
        return
    fresh_file = folder / f"epoch_{first['epoch']:04d}.seed{CONFIRM_SEED}{suffix}.json"
    if not fresh_file.exists():
        print(f"First >= {THRESHOLD}: epoch {first['epoch']}; its re-score on fresh seeds is not written.")
        return
    fresh = json.loads(fresh_file.read_text())["circle2"]["Ar"]
    met = fresh >= THRESHOLD
    print(
        f"First >= {THRESHOLD}: epoch {first['epoch']} after {first['wall_min']:.1f} min of training "
        f"({first['circle2_Ar']:.3f} over seeds 0-49); on seeds {CONFIRM_SEED}-{CONFIRM_SEED + 49}: {fresh:.3f}: "
        f"**{'met' if met else 'not met'}**."
    )
    shipped = best(250)
    calib = folder / f"epoch_{shipped:04d}.seed{CONFIRM_SEED}{suffix}.json"
    if calib.exists():  # are the fresh episodes harder? the shipped best.pt on them (not part of the rule)
        ar = next(r["circle2_Ar"] for r in rows if r["epoch"] == shipped)
        print(
            f"Beside the rule: the shipped best.pt (epoch {shipped}) on the same fresh seeds "
            f"{json.loads(calib.read_text())['circle2']['Ar']:.3f} ({ar:.3f} over seeds 0-49)."
        )


def comb2_pairs() -> None:
    trial, shipped = s46.runs(True)
    trial.update(s46.draws([HERE / "comb2_paper_s4"]))
    print("\n## Session 46's seed-4 Comb2 pair, finished (reported beside that rule, not counted by it)\n")
    print(
        "`comb2_paper_s4/`: `logmappaper` on Comb2, seed 4 (the config of `configs/logmap-comb2.yaml` since "
        "session 47), trained from scratch in session 47 to epoch 173, where that session's cutoff stopped it, "
        "and resumed here from its latest.pt (resume is exact). Its first 144 epochs equal session 46's own "
        "unfinished seed-4 run (stopped at epoch 144) in every compared field. Its wall time is not comparable "
        "(it shared the cores with a sweep). The other side is session 46's `ship_s4/`."
    )
    fresh = [s for s in (1, 2, 3, 4) if s in trial and s in shipped]
    print()
    s46.pair_table(trial, shipped, fresh, counted=False)
    diffs = [trial[s]["a"] - shipped[s]["a"] for s in fresh]
    sd = statistics.stdev(diffs)
    print(
        f"\nFresh seeds {', '.join(map(str, fresh))}: mean Env. a difference {statistics.mean(diffs):+.3f} "
        f"(sd {sd:.3f}, {statistics.mean(diffs) / (sd / len(diffs) ** 0.5):.1f} standard errors from 0), the "
        f"trial up in {sum(d > 0 for d in diffs)} of {len(diffs)}; trial mean Env. a "
        f"{statistics.mean(trial[s]['a'] for s in fresh):.3f}, shipped config "
        f"{statistics.mean(shipped[s]['a'] for s in fresh):.3f} (the paper's log map {s46.PAPER_A:.3f})."
    )


def main() -> None:
    print("# Session 48: time to train on the shipped logmap-comb1 run\n")
    print(
        "Generated by `summarize.py` from committed files (rule: `rules.md`). The run: the shipped card's own "
        "training (session 47's fresh-clone retrain, AMD EPYC, alone, 20.2 min); every tested checkpoint on "
        "circle2, 50 episodes (seeds 0-49), threads 1. DESIGN section 7: Ar >= 0.9 on circle2 within 1 hour."
    )
    shipped, resumed = log_rows(HERE / "logmap_comb1_run"), log_rows(HERE / "resumed_500")
    same = resumed[: len(shipped)] == shipped
    print(
        f"\nEpochs 251-500: a copy of the run resumed with `--epochs 500` (exact resume, the same learning rates), "
        f"alone (but for a minute of unit tests at its start); its log's first {len(shipped)} rows are the "
        "shipped run's "
        + ("(identical, timings included)." if same else "(**they differ**: the rows below do not pair).")
    )
    best500 = max(
        (float(r["ReachRate"]), int(r["epoch"])) for r in resumed if r["ReachRate"] not in ("", "nan")
    )
    print(f"The resumed run's best.pt: epoch {best500[1]} (test reach {best500[0]:.3f}).")
    report("Mean action (the protocol of every earlier time-to-train figure)", HERE / "sweep_mean", "")
    report("Sampled actions (Table II's protocol; beside the rule)", HERE / "sweep_sampled", ".sampled")
    comb2_pairs()


if __name__ == "__main__":
    main()
