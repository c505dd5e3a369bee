"""Session 35's tables: a 0.06 m robot-robot contact margin in the PPO training worlds, on an AMD EPYC.

    python benchmarks/results/session35-margin/summarize.py > benchmarks/results/session35-margin/summary.md

Each `margin_sS/` (`margin-comb1.yaml`: the shipped Comb1 log-map config with `robot_margin: 0.06`) holds the
run's config, log.csv, pretrain.csv and `eval_sampled_50ep.json` (Table II's protocol: 50 episodes, sampled
actions, on circle1 / circle2 / cross / corridor). Each pairs with the shipped config's default-kernel draw
of the same seed on this CPU type (sessions 31, 33 and 34, through session 34's `ship_run`). The rule is
`rules.md`.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
SEEDS = range(6)


def session34():
    """Session 34's summarize.py: its `ship_run` (seeds 0-7) and, through it, sessions 30-33's helpers."""
    spec = importlib.util.spec_from_file_location(
        "s34", HERE.parent / "session34-wide-confirm" / "summarize.py"
    )
    s34 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s34)
    return s34


def evaluation(run: Path) -> dict | None:
    """The run's Table II evaluation, or None while the run has not finished."""
    f = run / "eval_sampled_50ep.json"
    return json.loads(f.read_text()) if f.exists() else None


def pairs(ship_run, folder: Path = HERE, prefix: str = "margin_s") -> list[tuple[int, dict, dict]]:
    """(seed, shipped evaluation, trial evaluation) for each seed whose trial run `folder/prefix{seed}` has
    finished (session 36 reuses this with its own folder and prefix)."""
    out = []
    for seed in SEEDS:
        base, trial = evaluation(ship_run(seed)), evaluation(folder / f"{prefix}{seed}")
        if base is not None and trial is not None:
            out.append((seed, base, trial))
    return out


def mechanism_table(s30, rows, trial_name: str = "margin") -> None:
    """Robot-robot contact and timeout shares of robot-episodes per environment, shipped -> trial."""
    print(
        "\n### Where the robots end: robot-robot contact and timeouts, "
        f"shipped -> {trial_name} (robot-episodes)\n"
    )
    print(
        "| seed | "
        + " | ".join(f"{s} robot coll." for s in s30.SCEN)
        + " | "
        + " | ".join(f"{s} timeout" for s in s30.SCEN)
        + " |"
    )
    print("|---|" + "---|" * (2 * len(s30.SCEN)))
    for seed, base, trial in rows:
        coll = [f"{base[s]['collision_robot']:.3f} -> {trial[s]['collision_robot']:.3f}" for s in s30.SCEN]
        tout = [f"{base[s]['timeout']:.3f} -> {trial[s]['timeout']:.3f}" for s in s30.SCEN]
        print(f"| {seed} | " + " | ".join(coll + tout) + " |")
    if rows:
        n = len(rows)
        for key, name in (("collision_robot", "robot contact"), ("timeout", "timeouts")):
            means = [
                f"{s} {sum(b[s][key] for _, b, _ in rows) / n:.3f} -> {sum(t[s][key] for _, _, t in rows) / n:.3f}"
                for s in s30.SCEN
            ]
            print(f"\nmean {name} over {n} pair(s): " + ", ".join(means))


def verdict(s34, s30, rows, trial_name: str = "the margin", bd_floor: float = -0.02) -> None:
    """The rule of rules.md over the finished pairs (at least three), their paired means through session
    34's `reading`; session 36's rule is the same but for its b-d floor (`bd_floor`)."""
    if not rows:
        return
    n = len(rows)

    def cells(d: dict) -> tuple[float, float, float]:  # (b-d, corridor, b-e), as session 34's pairs give
        ar, bd, be = s30.scores(d)
        return bd, ar[3], be

    scored = [(seed, cells(b), cells(t)) for seed, b, t in rows]
    be, bd, up, _, pass_trial = s34.reading(scored, "", "by the shipped config", f"with {trial_name}")
    if n < 3:
        word = "undecided (fewer than three pairs)"
    elif be >= 0.06 and up >= n - 1 and bd >= bd_floor and 2 * pass_trial >= n:
        word = "helps"
    elif be <= 0.02 or (2 * pass_trial < n and be < 0.06):
        word = "no help"
    else:
        word = "undecided"
    print(f"\nrule (rules.md): **{word}**")


def report(
    title: str,
    folder: Path = HERE,
    prefix: str = "margin_s",
    label: str = "margin 0.06",
    short: str = "margin",
    verdict_name: str = "the margin",
    bd_floor: float = -0.02,
) -> None:
    """Every table of summary.md for the trial runs `folder/prefix{seed}` against the shipped config's AMD
    draws of the same seeds, then the rule's verdict (session 36 calls it with its own folder and names)."""
    s34 = session34()
    s33 = s34.session33()
    s32 = s33.session32()
    s30 = s32.load("session30-batch", "s30")

    def ship_run(seed: int) -> Path:
        return s34.ship_run(seed, s33)

    print(f"### {title} against the shipped config's draw of the same seed on this AMD EPYC\n")
    s30.comb1_table(
        folder,
        prefix,
        label,
        base_run=ship_run,
        base_label="shipped s{seed} (AMD)",
        base_name="pairs",
        seeds=SEEDS,
    )
    rows = pairs(ship_run, folder, prefix)
    mechanism_table(s30, rows, short)
    s32.training_table(
        [(f"shipped AMD s{seed}", ship_run(seed)) for seed, _, _ in rows]
        + [(f"{short} AMD s{seed}", folder / f"{prefix}{seed}") for seed, _, _ in rows]
    )
    verdict(s34, s30, rows, verdict_name, bd_floor)


def main() -> None:
    report("robot_margin 0.06")


if __name__ == "__main__":
    main()
