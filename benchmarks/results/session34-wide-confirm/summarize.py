"""Session 34's tables: (16, 32, 64) against the shipped (8, 16, 32) on fresh seeds 5-7, on an AMD EPYC.

    python benchmarks/results/session34-wide-confirm/summarize.py > benchmarks/results/session34-wide-confirm/summary.md

Each `ship_sS/` (the shipped config) and `wide_sS/` (session 33's `logmapwide-comb1.yaml`) holds the run's
config, log.csv, pretrain.csv and `eval_sampled_50ep.json` (Table II's protocol: 50 episodes, sampled
actions, on circle1 / circle2 / cross / corridor). Pairs share the seed, the CPU type and the code. The rule
is `rules.md`: it decides on the fresh seeds 5-7; the pooled seeds 0-7 (0-4 from sessions 31 and 33, seen
before this trial) are reported beside it.
"""

from __future__ import annotations

import importlib.util
import json
import statistics
from pathlib import Path

HERE = Path(__file__).resolve().parent
FRESH = (5, 6, 7)
CORRIDOR_PASS = 0.2  # rules.md: a run "passes" the corridor at Ar >= 0.2


def session33():
    """Session 33's summarize.py: its `amd_ship` (seeds 0-4) and, through it, sessions 30-32's helpers."""
    spec = importlib.util.spec_from_file_location("s33", HERE.parent / "session33-wide" / "summarize.py")
    s33 = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(s33)
    return s33


def ship_run(seed: int, s33) -> Path:
    """The shipped config's draw of `seed` on this CPU type, seeds 0-7."""
    return HERE / f"ship_s{seed}" if seed in FRESH else s33.amd_ship(seed)


def wide_run(seed: int, s33) -> Path:
    """The (16, 32, 64) draw of `seed` on this CPU type, seeds 0-7."""
    return (HERE if seed in FRESH else s33.HERE) / f"wide_s{seed}"


def evaluated(run: Path) -> bool:
    """Whether `run` has finished: its Table II evaluation is written (the last step of the chain)."""
    return (run / "eval_sampled_50ep.json").exists()


def pairs(s30, seeds, s33) -> list[tuple[int, tuple[float, float, float], tuple[float, float, float]]]:
    """(seed, shipped (b-d, corridor, b-e), wide (b-d, corridor, b-e)) for each seed whose both runs have
    their evaluation."""
    out = []
    for seed in seeds:
        runs = (ship_run(seed, s33), wide_run(seed, s33))
        if not all(evaluated(r) for r in runs):
            continue
        cells = []
        for r in runs:
            ar, bd, be = s30.scores(json.loads((r / "eval_sampled_50ep.json").read_text()))
            cells.append((bd, ar[3], be))
        out.append((seed, cells[0], cells[1]))
    return out


def reading(
    rows, title: str, shipped: str = "by the shipped widths", trial: str = "by (16, 32, 64)"
) -> tuple[float, float, int, int, int]:
    """Print and return the paired means of `pairs` rows: b-e gain, b-d gain, seeds with b-e up, and the
    corridor passes of the shipped and the trial runs (`shipped`, `trial`: how the line names them; session
    35's verdict reads its pairs through this too)."""
    n = len(rows)
    g_be = [w[2] - s[2] for _, s, w in rows]
    g_bd = [w[0] - s[0] for _, s, w in rows]
    up = sum(g > 0 for g in g_be)
    pass_ship = sum(s[1] >= CORRIDOR_PASS for _, s, _ in rows)
    pass_wide = sum(w[1] >= CORRIDOR_PASS for _, _, w in rows)
    sd = f", paired sd {statistics.stdev(g_be):.3f}" if n > 1 else ""
    lead = f"{title} " if title else ""
    print(
        f"\n{lead}over {n} pair(s) (seeds {', '.join(str(r[0]) for r in rows)}): mean paired b-e "
        f"{sum(g_be) / n:+.3f} (up in {up}{sd}), b-d {sum(g_bd) / n:+.3f}; corridor passed (>= "
        f"{CORRIDOR_PASS}) {shipped} in {pass_ship}, {trial} in {pass_wide}"
    )
    return sum(g_be) / n, sum(g_bd) / n, up, pass_ship, pass_wide


def verdict(rows) -> None:
    """The rule of rules.md over the fresh pairs."""
    if not rows:
        return
    n = len(rows)
    be, bd, up, pass_ship, pass_wide = reading(rows, "fresh seeds")
    if be >= 0.06 and up >= n - 1 and bd >= -0.02 and pass_wide > pass_ship:
        word = "wider helps"
    elif be <= 0.02 or (pass_wide <= pass_ship and be < 0.06):
        word = "no help"
    else:
        word = "undecided"
    print(f"\nrule (rules.md) over the fresh pair(s): **{word}**")


def main() -> None:
    s33 = session33()
    s32 = s33.session32()
    s30, s31 = s32.load("session30-batch", "s30"), s32.load("session31-linear", "s31")
    print("### (16, 32, 64) against the shipped config's draw of the same fresh seed on this AMD EPYC\n")
    s30.comb1_table(
        HERE,
        "wide_s",
        "(16, 32, 64)",
        base_run=lambda seed: ship_run(seed, s33),
        base_label="(8, 16, 32) s{seed} (AMD)",
        base_name="pairs",
        seeds=FRESH,
    )
    s32.training_table(
        [
            (f"(8, 16, 32) AMD s{seed}", ship_run(seed, s33))
            for seed in FRESH
            if evaluated(ship_run(seed, s33))
        ]
        + [
            (f"(16, 32, 64) AMD s{seed}", wide_run(seed, s33))
            for seed in FRESH
            if evaluated(wide_run(seed, s33))
        ]
    )
    verdict(pairs(s30, FRESH, s33))
    s31.warp_table(
        s30,
        "Pooled, not deciding: seeds 0-7 on this CPU type (0-4 from sessions 31 and 33, seen before this trial)",
        [
            ("(8, 16, 32) AMD", lambda seed: ship_run(seed, s33)),
            ("(16, 32, 64) AMD", lambda seed: wide_run(seed, s33)),
        ],
        seeds=range(8),
    )
    reading(pairs(s30, range(8), s33), "pooled")


if __name__ == "__main__":
    main()
