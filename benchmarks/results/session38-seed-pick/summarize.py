"""Session 38's tables: the best of K seeds, picked by the in-training test, as a recipe of its own.

    python benchmarks/results/session38-seed-pick/summarize.py > benchmarks/results/session38-seed-pick/summary.md

Reads the committed run folders only. Part 1 is over every earlier session's 250-epoch run that has log.csv
and a Table II evaluation (`eval_sampled_50ep.json`: 50 episodes, sampled actions, on circle1 / circle2 /
cross / corridor). Part 2 scores three sets of draws under the pick of rules.md: the shipped config on the
AMD EPYC (seeds 0-7, session 34's `ship_run`), on the Intel Xeon (seeds 0-5, session 30's `shipped_run`) and
`crowd_walls16` on the AMD EPYC (seeds 0-4 from session 36, 5-9 from this folder's `crowd16_sS/`). The rule
is `rules.md`.
"""

from __future__ import annotations

import importlib.util
import json
import math
import random
import re
import statistics
from collections import defaultdict
from pathlib import Path

from lognav.ship import pick_key, score_run

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
CROWD16_EARLIER = RESULTS / "session36-crowd16"
KS = (2, 3, 4)
K_RULE = 4
MIN_CROWD16 = 7  # rules.md: "over crowd16's draws (at least seven, else undecided)"


def session35():
    """Session 35's summarize.py: through it sessions 30-34's helpers (`ship_run`, `scores`, `log_rows`)."""
    spec = importlib.util.spec_from_file_location("s35", RESULTS / "session35-margin" / "summarize.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class Helpers:
    """The earlier sessions' functions this script reads runs with."""

    def __init__(self) -> None:
        self.s34 = session35().session34()
        self.s33 = self.s34.session33()
        self.s32 = self.s33.session32()
        self.s30 = self.s32.load("session30-batch", "s30")


def draw(h: Helpers, run: Path) -> dict | None:
    """One finished run: its pick score (`lognav.ship.score_run`: seed, best in-training test reach, i.e.
    best.pt's, and mean test reach over epochs 100-250), epochs trained, and b-d / corridor / b-e of its
    Table II evaluation; None while the run has no evaluation (or, in early sessions' folders, no
    config.yaml)."""
    ev = run / "eval_sampled_50ep.json"
    if not (ev.exists() and (run / "log.csv").exists() and (run / "config.yaml").exists()):
        return None
    scores = json.loads(ev.read_text())
    if not all(s in scores for s in h.s30.SCEN):
        return None
    score = score_run(run)
    if not (math.isfinite(score.best_reach) and math.isfinite(score.late_reach)):
        return None
    ar, bd, be = h.s30.scores(scores)
    epochs = int(h.s32.log_rows(run)[-1]["epoch"])
    return {
        "run": run,
        "score": score,
        "seed": score.seed,
        "best": score.best_reach,
        "late": score.late_reach,
        "epochs": epochs,
        "bd": bd,
        "e": ar[3],
        "be": be,
    }


def worth(draws: list[dict], k: int) -> tuple[float, float, float]:
    """Mean b-e, mean b-d and the sd of b-e of rules.md's pick (`lognav pick`: `lognav.ship.pick_key`'s
    order) over every `k`-subset of `draws`. Ranked best first, draw j (from 0) is the pick of the
    C(n - 1 - j, k - 1) subsets that hold it and only draws ranked below it, of C(n, k) in all."""
    ranked = sorted(draws, key=lambda d: pick_key(d["score"]), reverse=True)
    n = len(ranked)
    p = [math.comb(n - 1 - j, k - 1) / math.comb(n, k) for j in range(n)]
    be = sum(pj * d["be"] for pj, d in zip(p, ranked, strict=True))
    bd = sum(pj * d["bd"] for pj, d in zip(p, ranked, strict=True))
    var = sum(pj * (d["be"] - be) ** 2 for pj, d in zip(p, ranked, strict=True))
    return be, bd, math.sqrt(var)


def session_number(folder: str) -> int | None:
    """The session of results folder `folder` (`sessionNN-...` -> NN); None for the unnumbered early ones."""
    m = re.match(r"session(\d+)-", folder)
    return None if m is None else int(m.group(1))


def earlier_session(folder: str) -> bool:
    """Whether results folder `folder` is from before session 38 (the unnumbered folders are early
    sessions'), so later sessions' runs do not change part 1."""
    n = session_number(folder)
    return n is None or n < 38


def part1(h: Helpers) -> None:
    """Correlation of the best in-training test reach with Table II over every earlier session's run."""
    runs = []
    for ev in sorted(RESULTS.rglob("eval_sampled_50ep.json")):
        if not earlier_session(ev.relative_to(RESULTS).parts[0]):
            continue
        d = draw(h, ev.parent)
        if d is not None and d["epochs"] == 250:
            runs.append(d)
    print("## 1. Does the in-training test tell good draws from bad ones? (sessions before 38)\n")
    best = [d["best"] for d in runs]
    print(f"{len(runs)} committed 250-epoch runs with a sampled 50-episode b-e; Pearson r of the best")
    print("in-training test reach with:\n")
    print("| over | runs | b-d | b-e | corridor |")
    print("|---|---|---|---|---|")
    cells = [f"{statistics.correlation(best, [d[k] for d in runs]):.2f}" for k in ("bd", "be", "e")]
    print(f"| every run | {len(runs)} | " + " | ".join(cells) + " |")
    groups = defaultdict(list)
    for d in runs:
        if "reship" in str(d["run"]):
            continue  # session 23's re-ship copies runs that its own folder holds too
        groups[f"{d['run'].parent.name}/{d['run'].name.rsplit('_s', 1)[0]}"].append(d)
    within = {k: [] for k in ("best", "bd", "be", "e")}
    kept = [g for g in groups.values() if len(g) >= 3]
    for g in kept:
        for k in within:
            m = statistics.mean(d[k] for d in g)
            within[k] += [d[k] - m for d in g]
    cells = [f"{statistics.correlation(within['best'], within[k]):.2f}" for k in ("bd", "be", "e")]
    n = len(within["best"])
    print(
        f"| within recipes ({len(kept)} groups of >= 3 draws, each centred) | {n} | "
        + " | ".join(cells)
        + " |"
    )


def recipes(h: Helpers) -> dict[str, list[dict]]:
    """The three sets of draws of part 2, finished runs only."""
    amd = [draw(h, h.s34.ship_run(s, h.s33)) for s in range(8)]
    intel = [draw(h, h.s30.shipped_run(s)) for s in range(6)]
    crowd16 = [draw(h, CROWD16_EARLIER / f"crowd16_s{s}") for s in range(5)]
    crowd16 += [draw(h, HERE / f"crowd16_s{s}") for s in range(5, 10)]
    return {
        "shipped, AMD EPYC": [d for d in amd if d],
        "shipped, Intel Xeon": [d for d in intel if d],
        "crowd16, AMD EPYC": [d for d in crowd16 if d],
    }


def draws_table(name: str, draws: list[dict]) -> None:
    print(f"\n### {name}: {len(draws)} draws\n")
    print("| seed | best test reach | mean test reach 100-250 | b-d | corridor | b-e |")
    print("|---|---|---|---|---|---|")
    for d in draws:
        print(
            f"| {d['seed']} | {d['best']:.3f} | {d['late']:.3f} | {d['bd']:.3f} | {d['e']:.3f} | {d['be']:.3f} |"
        )
    be = [d["be"] for d in draws]
    r = [statistics.correlation([d["best"] for d in draws], [d[k] for d in draws]) for k in ("bd", "be", "e")]
    print(
        f"\nmean b-e {statistics.mean(be):.3f} (sd {statistics.stdev(be):.3f}); r of the best test reach with "
        f"b-d {r[0]:.2f}, b-e {r[1]:.2f}, corridor {r[2]:.2f}"
    )


def worth_table(sets: dict[str, list[dict]]) -> None:
    print("\n### Worth under the pick of K: mean over every K-subset of a set's draws\n")
    print(
        "| draws | K | subsets | pick's mean b-e | gain over the draws' mean | pick's b-e sd | pick's mean b-d |"
    )
    print("|---|---|---|---|---|---|---|")
    for name, draws in sets.items():
        mean_be = statistics.mean(d["be"] for d in draws)
        for k in KS:
            if len(draws) <= k:
                continue
            be, bd, sd = worth(draws, k)
            n = math.comb(len(draws), k)
            print(f"| {name} | {k} | {n} | {be:.3f} | {be - mean_be:+.3f} | {sd:.3f} | {bd:.3f} |")


def fresh_draws(sets: dict[str, list[dict]]) -> list[dict]:
    """This session's crowd16 draws (seeds 5-9, none seen when the rule was written)."""
    return [d for d in sets["crowd16, AMD EPYC"] if d["run"].parent == HERE]


def without_top(draws: list[dict]) -> list[dict]:
    """`draws` less the one with the highest b-e."""
    top = max(draws, key=lambda d: d["be"])
    return [d for d in draws if d is not top]


def verdict(sets: dict[str, list[dict]]) -> None:
    ship, crowd = sets["shipped, AMD EPYC"], sets["crowd16, AMD EPYC"]
    print(f"\n## 3. The rule, K = {K_RULE}: crowd16 against the shipped config, both on the AMD EPYC\n")
    be_c, bd_c, _ = worth(crowd, K_RULE)
    be_s, bd_s, _ = worth(ship, K_RULE)
    lo_c, _, _ = worth(without_top(crowd), K_RULE)
    lo_s, _, _ = worth(without_top(ship), K_RULE)
    print(
        f"crowd16's worth minus the shipped's: b-e {be_c - be_s:+.3f} ({be_c:.3f} against {be_s:.3f}), "
        f"b-d {bd_c - bd_s:+.3f}; with each set's highest-b-e draw left out: b-e {lo_c - lo_s:+.3f} "
        f"({lo_c:.3f} against {lo_s:.3f})"
    )
    if len(crowd) < MIN_CROWD16:
        word = f"undecided (crowd16 has {len(crowd)} draws, fewer than {MIN_CROWD16})"
    elif be_c - be_s >= 0.05 and bd_c - bd_s >= -0.01 and lo_c - lo_s >= 0.02:
        word = "helps"
    elif be_c - be_s <= 0.02:
        word = "no help"
    else:
        word = "undecided"
    fresh = fresh_draws(sets)
    if len(fresh) >= K_RULE:
        be_f, bd_f, _ = worth(fresh, K_RULE)
        print(
            f"\nbeside the rule, not deciding: over this session's {len(fresh)} crowd16 draws alone (seeds "
            f"{', '.join(str(d['seed']) for d in fresh)}, none seen when the rule was written) the pick of "
            f"{K_RULE} scores b-e {be_f:.3f}, b-d {bd_f:.3f}"
        )
    bootstrap(sets)
    print(f"\nrule (rules.md): **{word}**")


def bootstrap(sets: dict[str, list[dict]], resamples: int = 2000) -> None:
    """Beside the rule (added after it was fixed, not deciding): how far the K = 4 worth difference moves
    when each set's draws are resampled with replacement (seeded)."""
    ship, crowd = sets["shipped, AMD EPYC"], sets["crowd16, AMD EPYC"]
    rng = random.Random(38)
    diffs = sorted(
        worth(rng.choices(crowd, k=len(crowd)), K_RULE)[0] - worth(rng.choices(ship, k=len(ship)), K_RULE)[0]
        for _ in range(resamples)
    )
    lo, hi = diffs[int(0.05 * resamples)], diffs[int(0.95 * resamples) - 1]
    above = sum(d > 0 for d in diffs) / resamples
    print(
        f"\nbeside the rule, not deciding: over {resamples} bootstrap resamples of each set's draws the K = "
        f"{K_RULE} b-e difference lies in [{lo:+.3f}, {hi:+.3f}] (5-95 %), above zero in {above:.0%} of them"
    )


def fresh_pairs(h: Helpers, sets: dict[str, list[dict]]) -> None:
    """This session's crowd16 draws one by one against the shipped AMD draw of the same seed (seeds 0-7
    have one; "-" where none was trained)."""
    ship = {d["seed"]: d for d in sets["shipped, AMD EPYC"]}
    rows = fresh_draws(sets)
    if not rows:
        return
    print("\n### This session's crowd16 draws against the shipped AMD draw of the same seed\n")
    print(
        "| seed | shipped b-d | crowd16 b-d | shipped corridor | crowd16 corridor | shipped b-e | crowd16 b-e "
        "| b-e difference | wall (min) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for d in rows:
        s = ship.get(d["seed"])
        base = [f"{s[k]:.3f}" if s else "-" for k in ("bd", "e", "be")]
        diff = f"{d['be'] - s['be']:+.3f}" if s else "-"
        wall = float(h.s32.log_rows(d["run"])[-1]["wall_time"]) / 60
        print(
            f"| {d['seed']} | {base[0]} | {d['bd']:.3f} | {base[1]} | {d['e']:.3f} | {base[2]} | {d['be']:.3f} "
            f"| {diff} | {wall:.1f} |"
        )


def main() -> None:
    h = Helpers()
    part1(h)
    sets = recipes(h)
    print("\n## 2. The draws and their worth under the pick (rules.md)")
    for name, draws in sets.items():
        draws_table(name, draws)
    worth_table(sets)
    fresh_pairs(h, sets)
    verdict(sets)


if __name__ == "__main__":
    main()
