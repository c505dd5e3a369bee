"""Session 27's two rules against the shipped Comb1 recipe's draws of the same seeds (sampled, 50 ep).

    python benchmarks/results/session27-tanh-mean/summarize.py

Tanh trial: each run's `eval_sampled_50ep.json`, `probe.json` (goal-turn probe, mean action) and
`encounter.json` (encounter probe, sampled) in `tanh-comb1_sS/`. Rule 2: each retrain's `picks.json`
(`../session26-goal-turn/ckpt_select.py --json`: every tested checkpoint's test reach, pairs arrive and
combined score) and, where the pick moved, `eval_newpick_sampled_50ep.json` in `retrain_sS/`. The
shipped recipe's seeds (the old picks) are `../session22-crowd12/crowd12-comb1_sS/`.
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCEN = ("circle1", "circle2", "cross", "corridor")


def shipped(seed: int) -> Path:
    return HERE.parent / "session22-crowd12" / f"crowd12-comb1_s{seed}" / "eval_sampled_50ep.json"


def cells(path: Path) -> list[float]:
    d = json.loads(path.read_text())
    return [d[s]["Ar"] for s in SCEN]


def main() -> None:
    print(
        "| seed | circle1 | circle2 | cross | corridor | b-d | b-e | goal-turn | pairs collided |"
        " shipped recipe b-d / b-e |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    dbd, dbe, up = [], [], 0
    for seed in range(3):
        run = HERE / f"tanh-comb1_s{seed}"
        if not (run / "eval_sampled_50ep.json").exists():
            continue
        a, b = cells(run / "eval_sampled_50ep.json"), cells(shipped(seed))
        probe = json.loads((run / "probe.json").read_text())[0]["arrive"]
        pairs = json.loads((run / "encounter.json").read_text())[0]["pair_collided"]
        bd, be, sbd, sbe = sum(a[:3]) / 3, sum(a) / 4, sum(b[:3]) / 3, sum(b) / 4
        dbd.append(bd - sbd)
        dbe.append(be - sbe)
        up += be > sbe
        row = " | ".join(f"{x:.3f}" for x in a)
        print(f"| {seed} | {row} | {bd:.3f} | {be:.3f} | {probe:.3f} | {pairs:.3f} | {sbd:.3f} / {sbe:.3f} |")
    if not dbe:
        return
    n = len(dbe)
    mbd, mbe = sum(dbd) / n, sum(dbe) / n
    print(f"\nseeds {n}: paired b-d change {mbd:+.3f}, paired b-e change {mbe:+.3f}, b-e up in {up} of {n}")
    if n < 3:
        print("rule: fewer than three seeds, no decision")
    else:
        ok = mbe >= 0.05 and up >= 2 and mbd >= -0.02
        print(f"rule (b-e >= +0.05, up in >= 2 of 3, b-d >= -0.02): {'candidate' if ok else 'not adopted'}")
    print(
        "\n| seed | timeout b / c / d / e | collision b / c / d / e | shipped timeout | shipped collision |"
    )
    print("|---|---|---|---|---|")
    for seed in range(n):
        a = json.loads((HERE / f"tanh-comb1_s{seed}" / "eval_sampled_50ep.json").read_text())
        b = json.loads(shipped(seed).read_text())
        cols = [" / ".join(f"{d[s][k]:.3f}" for s in SCEN) for k in ("timeout", "collision") for d in (a, b)]
        print(f"| {seed} | {cols[0]} | {cols[2]} | {cols[1]} | {cols[3]} |")


def selection() -> None:
    """Rule 2: the pick with the encounter pairs as a third test scenario against the shipped rule's."""
    print(
        "\n| seed | old pick: epoch, reach, pairs | new pick: epoch, reach, pairs | new pick cells | b-e old / new |"
    )
    print("|---|---|---|---|---|")
    changes = [0.0]  # seed 0: session 26's run kept its pick
    print("| 0 | 100 (session 26) | unchanged | | 0.768 / 0.768 |")
    for seed in (1, 2, 3):
        run = HERE / f"retrain_s{seed}"
        if not (run / "picks.json").exists():
            continue
        d = json.loads((run / "picks.json").read_text())
        old, new = d["old"], d["new"]
        fmt = lambda r: f"{r[0]}, {r[1]:.3f}, {r[2]:.3f}"  # noqa: E731
        b = cells(shipped(seed))
        if new[0] == old[0]:
            a, cell = b, ""
        else:
            a = cells(run / "eval_newpick_sampled_50ep.json")
            cell = " / ".join(f"{x:.3f}" for x in a)
        changes.append(sum(a) / 4 - sum(b) / 4)
        print(f"| {seed} | {fmt(old)} | {fmt(new)} | {cell} | {sum(b) / 4:.3f} / {sum(a) / 4:.3f} |")
    mean = sum(changes) / len(changes)
    ok = mean >= 0.02 and min(changes) >= -0.05
    print(
        f"\nseeds 0-{len(changes) - 1}: paired b-e changes {' / '.join(f'{c:+.3f}' for c in changes)}, "
        f"mean {mean:+.3f}; rule 2 (mean >= +0.02, none below -0.05): {'candidate' if ok else 'not adopted'}"
    )


def logmapmax() -> None:
    """Observation 3: logmapmax under today's Comb1 recipe (decides nothing)."""
    print(
        "\n| seed | circle1 | circle2 | cross | corridor | b-d | b-e | pairs collided | robot collisions b / c / d |"
        " shipped recipe b-d / b-e |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    dbd, dbe = [], []
    for seed in range(3):
        run = HERE / f"logmapmax-comb1_s{seed}"
        if not (run / "eval_sampled_50ep.json").exists():
            continue
        d = json.loads((run / "eval_sampled_50ep.json").read_text())
        a, b = cells(run / "eval_sampled_50ep.json"), cells(shipped(seed))
        pairs = json.loads((run / "encounter.json").read_text())[0]["pair_collided"]
        robots = " / ".join(f"{d[s]['collision_robot']:.3f}" for s in SCEN[:3])
        bd, be, sbd, sbe = sum(a[:3]) / 3, sum(a) / 4, sum(b[:3]) / 3, sum(b) / 4
        dbd.append(bd - sbd)
        dbe.append(be - sbe)
        row = " | ".join(f"{x:.3f}" for x in a)
        print(f"| {seed} | {row} | {bd:.3f} | {be:.3f} | {pairs:.3f} | {robots} | {sbd:.3f} / {sbe:.3f} |")
    if dbe:
        n = len(dbe)
        print(f"\nseeds {n}: paired b-d change {sum(dbd) / n:+.3f}, paired b-e change {sum(dbe) / n:+.3f}")


if __name__ == "__main__":
    main()
    selection()
    logmapmax()
