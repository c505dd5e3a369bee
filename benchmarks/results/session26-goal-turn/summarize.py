"""Session 26's near-goal trials against the shipped Comb1 recipe's draws of the same seeds (sampled, 50 ep).

    python benchmarks/results/session26-goal-turn/summarize.py

Reads each trial run's `eval_sampled_50ep.json` and `probe.json` here, and the crowd12 log-map draws
(the shipped recipe) from `../session22-crowd12/` and `../session23-crowd12-confirm/`.
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCEN = ("circle1", "circle2", "cross", "corridor")
TRIALS = {"crowd_turn (trial 1)": "turn-comb1_s{}", "open_turn (trial 2)": "openturn-comb1_s{}"}


def shipped(seed: int) -> Path:
    base = "session22-crowd12" if seed <= 3 else "session23-crowd12-confirm"
    return HERE.parent / base / f"crowd12-comb1_s{seed}" / "eval_sampled_50ep.json"


def cells(path: Path) -> list[float]:
    d = json.loads(path.read_text())
    return [d[s]["Ar"] for s in SCEN]


def main() -> None:
    print(
        "| trial | seed | circle1 | circle2 | cross | corridor | b-d | b-e | probe | shipped recipe b-d / b-e |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, pattern in TRIALS.items():
        dbd, dbe = [], []
        for seed in range(6):
            run = HERE / pattern.format(seed)
            if not (run / "eval_sampled_50ep.json").exists():
                continue
            a, b = cells(run / "eval_sampled_50ep.json"), cells(shipped(seed))
            probe = json.loads((run / "probe.json").read_text())[0]["arrive"]
            bd, be = sum(a[:3]) / 3, sum(a) / 4
            sbd, sbe = sum(b[:3]) / 3, sum(b) / 4
            dbd.append(bd - sbd)
            dbe.append(be - sbe)
            row = " | ".join(f"{x:.3f}" for x in a)
            print(f"| {name} | {seed} | {row} | {bd:.3f} | {be:.3f} | {probe:.3f} | {sbd:.3f} / {sbe:.3f} |")
        if dbd:
            print(
                f"| {name}: paired mean change | | | | | | {sum(dbd) / len(dbd):+.3f} | "
                f"{sum(dbe) / len(dbe):+.3f} | | |"
            )


def failures() -> None:
    """Timeouts and collisions (share of robot-episodes) on circle1 / circle2 / cross, trial against shipped."""
    print()
    print(
        "| run | seed | timeout b / c / d | collision b / c / d | shipped recipe timeout | shipped collision |"
    )
    print("|---|---|---|---|---|---|")
    for name, pattern in TRIALS.items():
        for seed in range(6):
            run = HERE / pattern.format(seed) / "eval_sampled_50ep.json"
            if not run.exists():
                continue
            a, b = json.loads(run.read_text()), json.loads(shipped(seed).read_text())
            cols = [
                " / ".join(f"{d[s][k]:.3f}" for s in SCEN[:3])
                for k in ("timeout", "collision")
                for d in (a, b)
            ]
            print(f"| {name} | {seed} | {cols[0]} | {cols[2]} | {cols[1]} | {cols[3]} |")


if __name__ == "__main__":
    main()
    failures()
