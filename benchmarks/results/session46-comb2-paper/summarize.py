"""Session 46: `logmappaper` on Comb2 (Env. a), fresh seeds paired with AMD draws of the shipped Comb2 config.

    python benchmarks/results/session46-comb2-paper/summarize.py > benchmarks/results/session46-comb2-paper/summary.md

Reads the committed run folders only: this folder's `check_s1/` (the pairing check), `paper_s*/` (the trial)
and `ship_s*/` (the shipped config's draws run here), session 30's `comb2_s0/`, `comb2_s1/` and session 45's
probe `paper_s0/`. Each evaluated folder holds `eval_sampled_50ep.json` (Table II's protocol: env_a_crowd and
env_a_narrow, 50 sampled episodes each). The rule is `rules.md`: it decides on the fresh seeds 1-4 alone.
"""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from paired_trial import RESULTS, compare_logs, log_rows  # noqa: E402

from lognav.eval.paper import TABLE_II, env_a_pooled  # noqa: E402

S30 = RESULTS / "session30-batch"
PROBE = RESULTS / "session45-comb2-probe" / "paper_s0"
FRESH = (1, 2, 3, 4)  # rules.md: the seeds that decide; seed 0 is seen
PAPER_A = TABLE_II["a"]["logmap"][0]  # the paper's log map on Env. a (Ar)


def env_a(run: Path) -> dict:
    """A Comb2 run's seed, Ar on env_a_crowd / env_a_narrow and pooled (Env. a), Env. a's Aav (rad/s, over
    the robot-steps of both scenarios, as Table II pools it), the channel's static and
    robot contacts and timeouts, its best in-training test reach with the epoch, and its wall time (min)."""
    ev = json.loads((run / "eval_sampled_50ep.json").read_text())
    crowd, narrow = ev["env_a_crowd"], ev["env_a_narrow"]
    steps = crowd["n_robot_steps"] + narrow["n_robot_steps"]
    aav = (crowd["Aav"] * crowd["n_robot_steps"] + narrow["Aav"] * narrow["n_robot_steps"]) / steps
    rows = log_rows(run)
    tests = [(float(r["ReachRate"]), int(r["epoch"])) for r in rows if r["ReachRate"] not in ("", "nan")]
    best = max(tests, key=lambda t: (t[0], -t[1]))  # the first epoch with the highest reach: best.pt's
    return {
        "seed": yaml.safe_load((run / "config.yaml").read_text())["seed"],
        "crowd": crowd["Ar"],
        "narrow": narrow["Ar"],
        "a": env_a_pooled(ev),
        "aav": aav,
        "static": narrow["collision_static"],
        "robot": narrow["collision_robot"],
        "timeout": narrow["timeout"],
        "best": best,
        "wall": float(rows[-1]["wall_time"]) / 60,
    }


def draws(paths: list[Path]) -> dict[int, dict]:
    """The evaluated runs among `paths`, by seed."""
    found = [env_a(p) for p in paths if (p / "eval_sampled_50ep.json").exists()]
    return {d["seed"]: d for d in found}


def runs(check_ok: bool = True) -> tuple[dict[int, dict], dict[int, dict]]:
    """The trial's draws (this folder's `paper_s*` and the probe's seed 0) and the shipped config's (this
    folder's `ship_s*`, session 30's seeds 0 and 1; seed 1 only if the pairing check held), by seed."""
    trial = draws(sorted(HERE.glob("paper_s*")) + [PROBE])
    shipped = draws(sorted(HERE.glob("ship_s*")) + [S30 / "comb2_s0", S30 / "comb2_s1"])
    if not check_ok:
        shipped.pop(1, None)
    return trial, shipped


def table(title: str, by_seed: dict[int, dict]) -> None:
    print(f"\n### {title}\n")
    print(
        "| seed | env_a_crowd | env_a_narrow | Env. a | Env. a Aav | narrow static / robot / timeout "
        "| best test (epoch) | wall (min) |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for s in sorted(by_seed):
        d = by_seed[s]
        print(
            f"| {s} | {d['crowd']:.3f} | {d['narrow']:.3f} | {d['a']:.3f} | {d['aav']:.3f} "
            f"| {d['static']:.3f} / {d['robot']:.3f} / "
            f"{d['timeout']:.3f} | {d['best'][0]:.3f} ({d['best'][1]}) | {d['wall']:.1f} |"
        )


def pair_table(
    trial: dict[int, dict], shipped: dict[int, dict], seeds: list[int], counted: bool = True
) -> None:
    """Markdown rows trial / shipped per seed (both halves, Env. a, the difference); with `counted`, a last
    column says whether rules.md counts the seed."""
    print(
        "| seed | env_a_crowd trial / shipped | env_a_narrow trial / shipped | Env. a trial / shipped "
        "| difference |" + (" counted |" if counted else "")
    )
    print("|---|---|---|---|---|" + ("---|" if counted else ""))
    for s in seeds:
        t, r = trial[s], shipped[s]
        last = f" {'yes' if s in FRESH else 'no (seen)'} |" if counted else ""
        print(
            f"| {s} | {t['crowd']:.3f} / {r['crowd']:.3f} | {t['narrow']:.3f} / {r['narrow']:.3f} | "
            f"{t['a']:.3f} / {r['a']:.3f} | {t['a'] - r['a']:+.3f} |" + last
        )


def verdict(diffs: list[float], crowd_diffs: list[float]) -> str:
    """rules.md: confirmed / no help / unclear from the fresh pairs' Env. a and env_a_crowd differences."""
    gain, up = statistics.mean(diffs), sum(d > 0 for d in diffs)
    need_up = len(diffs) - 1 if len(diffs) >= 3 else len(diffs)
    if gain >= 0.03 and up >= need_up and statistics.mean(crowd_diffs) >= -0.03:
        return "confirmed"
    if gain < 0.01:
        return "no help"
    return "unclear"


def main() -> None:
    print("# Session 46: `logmappaper` on Comb2, fresh seeds\n")
    print(
        "Generated by `summarize.py` from the committed run folders (rule: `rules.md`). Table II's protocol for"
    )
    print(
        "Env. a: env_a_crowd + env_a_narrow, 50 sampled episodes each (seeds 0-49), 600 robot-episodes pooled."
    )
    print("AMD EPYC, 2 cores.")

    ours, _, fields, same = compare_logs(HERE / "check_s1", S30 / "comb2_s1")
    print("\n## Pairing check\n")
    print(
        f"`check_s1/log.csv` (configs/logmap-comb2.yaml, seed 1, `--epochs {len(ours)}`, today's code) against "
        f"session 30's `comb2_s1/log.csv`, {len(fields)} fields a row (timings and the test reach aside): "
        + ("**identical**: seed 1 pairs." if same else "**different**: seed 1 pairs with nothing (rules.md).")
    )

    trial, shipped = runs(same)
    print("\n## Draws")
    table("logmappaper (seed 0: session 45's probe; 1-4: this session)", trial)
    table("shipped config, AMD EPYC (seeds 0-1: session 30; 2-4: this session)", shipped)

    pairs = [s for s in sorted(trial) if s in shipped]
    print("\n## Paired with the same seeds\n")
    pair_table(trial, shipped, pairs)
    fresh = [s for s in pairs if s in FRESH]
    if not fresh:
        return
    diffs = [trial[s]["a"] - shipped[s]["a"] for s in fresh]
    crowd = [trial[s]["crowd"] - shipped[s]["crowd"] for s in fresh]
    narrow = [trial[s]["narrow"] - shipped[s]["narrow"] for s in fresh]
    up = sum(d > 0 for d in diffs)
    seeds = ("seeds " if len(fresh) > 1 else "seed ") + ", ".join(map(str, fresh))
    line = (
        f"\nFresh pairs ({seeds}): mean Env. a difference {statistics.mean(diffs):+.3f} "
        f"(env_a_crowd {statistics.mean(crowd):+.3f}, env_a_narrow {statistics.mean(narrow):+.3f}), "
        f"the trial up in {up} of {len(fresh)}. "
    )
    if len(fresh) >= 3:
        print(line + f"Rule: **{verdict(diffs, crowd)}**.")
    elif len(fresh) == 2:
        print(line + f"Rule (two pairs): **{verdict(diffs, crowd)}, provisional**.")
    else:
        print(line + "One pair decides nothing (rules.md).")
    every = [trial[s]["a"] - shipped[s]["a"] for s in pairs]
    if len(every) > 1:
        mean, sd = statistics.mean(every), statistics.stdev(every)
        trial_a = statistics.mean(trial[s]["a"] for s in pairs)
        shipped_a = statistics.mean(shipped[s]["a"] for s in pairs)
        print(
            f"\nAll {len(every)} pairs with seed 0 (not part of the rule): mean {mean:+.3f}, sd {sd:.3f}, "
            f"{mean / (sd / len(every) ** 0.5):.1f} standard errors from 0; trial mean Env. a {trial_a:.3f}, "
            f"shipped {shipped_a:.3f} (the paper's log map {PAPER_A:.3f})."
        )


if __name__ == "__main__":
    main()
