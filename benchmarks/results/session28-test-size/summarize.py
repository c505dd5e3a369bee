"""Session 28's three rules against the shipped Comb1 recipe's draws of the same seeds (sampled, 50 ep).

    python benchmarks/results/session28-test-size/summarize.py

Rule 1: `reselect_sS.json` (`reselect.py`: every tested checkpoint's test reach over 10 and 20 episodes, the
old and new picks) and, where the pick moved, `eval_new20_sS.json`. Rule 2: `eval_avg160_sS.json` (the
weight average of epochs 160-250) and the observation `eval_avg100_sS.json` (epochs 100-250). Rule 3:
`logmapmax-comb1_sS/` for seeds 3-5 (this session) and `../session27-tanh-mean/logmapmax-comb1_sS/` for
seeds 0-2. The shipped recipe's draws: `../session22-crowd12/crowd12-comb1_sS/` (seeds 0-3) and
`../session23-crowd12-confirm/crowd12-comb1_sS/` (seeds 4-5).
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
SCEN = ("circle1", "circle2", "cross", "corridor")


def shipped(seed: int) -> Path:
    folder = "session22-crowd12" if seed < 4 else "session23-crowd12-confirm"
    return RESULTS / folder / f"crowd12-comb1_s{seed}" / "eval_sampled_50ep.json"


def logmapmax(seed: int) -> Path:
    folder = RESULTS / "session27-tanh-mean" if seed < 3 else HERE
    return folder / f"logmapmax-comb1_s{seed}"


def cells(path: Path) -> list[float]:
    d = json.loads(path.read_text())
    return [d[s]["Ar"] for s in SCEN]


def table(title: str, rows: list[tuple[str, list[float], list[float], str]]) -> tuple[list, list]:
    """Print `rows` (label, new cells, shipped cells, extra) with b-d / b-e and their paired changes."""
    print(f"\n### {title}\n")
    print(
        "| seed | circle1 | circle2 | cross | corridor | b-d | b-e | shipped b-d / b-e | change b-d / b-e |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    dbd, dbe = [], []
    for label, a, b, extra in rows:
        bd, be, sbd, sbe = sum(a[:3]) / 3, sum(a) / 4, sum(b[:3]) / 3, sum(b) / 4
        dbd.append(bd - sbd)
        dbe.append(be - sbe)
        cs = " | ".join(f"{x:.3f}" for x in a)
        print(
            f"| {label}{extra} | {cs} | {bd:.3f} | {be:.3f} | {sbd:.3f} / {sbe:.3f} |"
            f" {bd - sbd:+.3f} / {be - sbe:+.3f} |"
        )
    if dbe:
        n = len(dbe)
        print(
            f"\nmean paired change over {n} seeds: b-d {sum(dbd) / n:+.3f}, b-e {sum(dbe) / n:+.3f};"
            f" b-e up in {sum(d > 0 for d in dbe)} of {n}"
        )
    return dbd, dbe


def main() -> None:
    # rule 1: the pick with 20 test episodes
    print("### Rule 1: picks with 10 and 20 test episodes (crowd + circle, mean action)\n")
    print("| seed | pick (10) epoch, reach10 / reach20 | pick (20) epoch, reach10 / reach20 |")
    print("|---|---|---|")
    rows1 = []
    for seed in range(4):
        f = HERE / f"reselect_s{seed}.json"
        if not f.exists():
            continue
        d = json.loads(f.read_text())
        by = {r["epoch"]: r for r in d["rows"]}
        o, n = by[d["old"]], by[d["new"]]
        print(
            f"| {seed} | {o['epoch']}, {o['reach10']:.3f} / {o['reach20']:.3f} |"
            f" {n['epoch']}, {n['reach10']:.3f} / {n['reach20']:.3f} |"
        )
        b = cells(shipped(seed))
        if d["old"] == d["new"]:
            rows1.append((str(seed), b, b, " (same pick)"))
        elif (HERE / f"eval_new20_s{seed}.json").exists():
            rows1.append((str(seed), cells(HERE / f"eval_new20_s{seed}.json"), b, f" (epoch {d['new']})"))
    table("Rule 1: best.pt with 20 test episodes against the shipped rule's (10)", rows1)
    for name, title in (
        ("avg160", "Rule 2: weight average of epochs 160-250"),
        ("avg100", "Observation: weight average of epochs 100-250"),
    ):
        rows = [
            (str(s), cells(HERE / f"eval_{name}_s{s}.json"), cells(shipped(s)), "")
            for s in range(4)
            if (HERE / f"eval_{name}_s{s}.json").exists()
        ]
        table(title, rows)
    rows3 = []
    for seed in range(6):
        run = logmapmax(seed)
        if not (run / "eval_sampled_50ep.json").exists():
            continue
        pairs = json.loads((run / "encounter.json").read_text())[0]["pair_collided"]
        rows3.append(
            (
                str(seed),
                cells(run / "eval_sampled_50ep.json"),
                cells(shipped(seed)),
                f" (pairs collided {pairs:.3f})",
            )
        )
    table("Rule 3: logmapmax against the shipped log map, same seeds", rows3)


if __name__ == "__main__":
    main()
