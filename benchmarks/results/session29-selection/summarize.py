"""Session 29's tables against the shipped Comb1 recipe's draws of the same seeds (sampled, 50 episodes).

    python benchmarks/results/session29-selection/summarize.py

Rule 1: `picks.py`'s picks (best.pt on crowd_walls12 + circle); only seed 0's moved, to epoch 240
(`selection_s0_epoch240/`). Observation: the deployed logmap-comb2 on b-e (`logmap-comb2-on-b-e/`). Rule 2:
`narrow-comb1_sS/` (Comb1 plus two narrow worlds). The shipped recipe's draws:
`../session22-crowd12/crowd12-comb1_sS/eval_sampled_50ep.json`.
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCEN = ("circle1", "circle2", "cross", "corridor")


def cells(path: Path) -> dict:
    return json.loads(path.read_text())


def shipped(seed: int) -> dict:
    return cells(HERE.parent / "session22-crowd12" / f"crowd12-comb1_s{seed}" / "eval_sampled_50ep.json")


def row(label: str, d: dict, base: dict | None, paired: bool = True) -> tuple[str, float, float]:
    ar = [d[s]["Ar"] for s in SCEN]
    bd, be = sum(ar[:3]) / 3, sum(ar) / 4
    extra = " - | - |" if paired else ""
    if base is not None:
        b = [base[s]["Ar"] for s in SCEN]
        extra = f" {bd - sum(b[:3]) / 3:+.3f} | {be - sum(b) / 4:+.3f} |"
    robot = " / ".join(f"{d[s]['collision_robot']:.3f}" for s in SCEN)
    timeout = f"{d['corridor']['timeout']:.3f}"
    print(
        f"| {label} | "
        + " | ".join(f"{a:.3f}" for a in ar)
        + f" | {bd:.3f} | {be:.3f} |{extra} {robot} | {timeout} |"
    )
    return label, bd, be


def header(paired: bool) -> None:
    cols = ["", *SCEN, "b-d", "b-e"] + (["paired b-d", "paired b-e"] if paired else [])
    cols += ["robot collisions b / c / d / e", "corridor timeouts"]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))


def main() -> None:
    print("### Rule 1: best.pt on crowd_walls12 + circle (only seed 0's pick moved: epoch 100 -> 240)\n")
    header(True)
    row(
        "seed 0, epoch 240 (new pick)",
        cells(HERE / "selection_s0_epoch240" / "eval_sampled_50ep.json"),
        shipped(0),
    )
    row("seed 0, epoch 100 (shipped pick)", shipped(0), None)
    print("\n### Observation: the deployed logmap-comb2 (Comb2, seed 0) on Comb1's environments\n")
    header(False)
    row("logmap-comb2 (shipped)", cells(HERE / "logmap-comb2-on-b-e" / "eval_sampled_50ep.json"), None, False)
    row("logmap-comb1 (shipped)", shipped(0), None, False)
    runs = sorted(HERE.glob("narrow-comb1_s*/eval_sampled_50ep.json"))
    if runs:
        print("\n### Rule 2: Comb1 + two narrow worlds, paired with the shipped recipe's seeds\n")
        header(True)
        gains = []
        for p in runs:
            seed = int(p.parent.name.split("_s")[1])
            new, base = cells(p), shipped(seed)
            _, bd, be = row(f"seed {seed}", new, base)
            _, bd0, be0 = row(f"seed {seed}, shipped recipe", base, None)
            gains.append((bd - bd0, be - be0))
        n = len(gains)
        print(
            f"\nmean paired change over {n} seeds: b-d {sum(g[0] for g in gains) / n:+.3f}, "
            f"b-e {sum(g[1] for g in gains) / n:+.3f}"
        )


if __name__ == "__main__":
    main()
