"""What the paired-trial summaries share (sessions 41, 42 and 44): a Comb1 log-map trial against the AMD EPYC draws
of the shipped config, paired by seed, and the decision rule those sessions' rules.md fix.

A session's `summarize.py` calls `summarize(its folder, heading, trial run glob, trial label)`. It reads the
committed run folders only: the trial's (config.yaml, log.csv, the Table II evaluation `eval_sampled_50ep.json`:
50 episodes, sampled, circle1 / circle2 / cross / corridor), the session's `pairing_check/log.csv` (two epochs
of the shipped config, seed 0, that session's code) and the shipped config's AMD draws: session 31's
`ship_s0-3`, session 33's `ship_s4`, session 34's `ship_s7`.
"""

from __future__ import annotations

import csv
import json
import statistics
from pathlib import Path

import yaml

RESULTS = Path(__file__).resolve().parent
SCENARIOS = ("circle1", "circle2", "cross", "corridor")
CORRIDOR_PASS = 0.2  # rules.md: "the corridor >= 0.2"
AMD_SHIPPED = [RESULTS / "session31-linear" / f"ship_s{s}" for s in range(4)] + [
    RESULTS / "session33-wide" / "ship_s4",
    RESULTS / "session34-wide-confirm" / "ship_s7",
]
TIMING = {"samples_per_s", "wall_time", "t_collect", "t_update", "t_eval", "t_sim", "t_encode", "t_inference"}
UNCOMPARED = TIMING | {"ReachRate"}  # a run tests its last epoch: the check's epoch 2, not session 31's


def log_rows(run: Path) -> list[dict]:
    with open(run / "log.csv", newline="") as f:
        return list(csv.DictReader(f))


def scores(path: Path) -> dict:
    """A Table II evaluation's Ar and Aav per scenario, b-d, b-e and the corridor's robot-contact and timeout
    rates. `path`: `{scenario: metrics}` as `lognav eval --json` writes it, or `{policy: {scenario: metrics}}`
    with one policy as `benchmarks/accel_limits.py --json` writes it."""
    ev = json.loads(path.read_text())
    if len(ev) == 1 and not set(ev) & set(SCENARIOS):
        (ev,) = ev.values()
    ar = [ev[s]["Ar"] for s in SCENARIOS]
    return {
        "ar": ar,
        "aav": [ev[s]["Aav"] for s in SCENARIOS],
        "bd": statistics.mean(ar[:3]),
        "be": statistics.mean(ar),
        "robot": ev["corridor"]["collision_robot"],
        "timeout": ev["corridor"]["timeout"],
    }


def draw(run: Path, evaluation: str = "eval_sampled_50ep.json") -> dict:
    """A run's seed, its `scores` from the JSON file `evaluation` in `run`, best test reach and wall time."""
    rows = log_rows(run)
    tests = [float(r["ReachRate"]) for r in rows if r["ReachRate"] not in ("", "nan")]
    return {
        "seed": yaml.safe_load((run / "config.yaml").read_text())["seed"],
        **scores(run / evaluation),
        "best": max(tests),
        "wall": float(rows[-1]["wall_time"]) / 60,
    }


def evaluated(folder: Path, glob: str) -> list[dict]:
    """The draws of the run folders `folder/<glob>` whose Table II evaluation is written, by folder name."""
    return [draw(r) for r in sorted(folder.glob(glob)) if (r / "eval_sampled_50ep.json").exists()]


def table(title: str, draws: list[dict]) -> None:
    print(f"\n### {title}\n")
    print(
        "| seed | "
        + " | ".join(SCENARIOS)
        + " | b-d | b-e | corridor robot / timeout | best test | wall (min) |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for d in draws:
        cells = " | ".join(f"{a:.3f}" for a in d["ar"])
        print(
            f"| {d['seed']} | {cells} | {d['bd']:.3f} | {d['be']:.3f} | {d['robot']:.3f} / {d['timeout']:.3f} "
            f"| {d['best']:.3f} | {d['wall']:.1f} |"
        )
    if draws:
        passed = sum(d["ar"][3] >= CORRIDOR_PASS for d in draws)
        print(
            f"\nmean b-d {statistics.mean(d['bd'] for d in draws):.3f}, b-e "
            f"{statistics.mean(d['be'] for d in draws):.3f}, corridor >= {CORRIDOR_PASS} in {passed} of {len(draws)}"
        )


def compare_logs(check: Path, reference: Path) -> tuple[list[dict], list[dict], list[str], bool]:
    """A check run's log.csv rows, the reference run's first as many, the fields compared (timings and the
    test reach aside) and whether every compared field is equal."""
    ours = log_rows(check)
    theirs = log_rows(reference)[: len(ours)]
    fields = [k for k in ours[0] if k not in UNCOMPARED]
    same = all(a[k] == b[k] for a, b in zip(ours, theirs, strict=True) for k in fields)
    return ours, theirs, fields, same


def pairing_check(here: Path) -> None:
    """rules.md's check: today's code trains session 31's seed-0 run (log.csv rows 1-2, timings aside);
    `here`: the session's folder, holding `pairing_check/log.csv`."""
    ours, theirs, fields, same = compare_logs(
        here / "pairing_check", RESULTS / "session31-linear" / "ship_s0"
    )
    print("\n## Pairing check\n")
    print(
        f"`pairing_check/log.csv` (configs/logmap-comb1.yaml, seed 0, `--epochs {len(ours)}`, today's code) against "
        f"session 31's `ship_s0/log.csv`, {len(fields)} fields a row (timings aside, and the test reach: a run tests "
        "its last epoch, so the check tested epoch 2): "
        + ("**identical**: the pairing holds." if same else "**different**: the pairing is void (rules.md).")
    )
    speed = [float(a["samples_per_s"]) / float(b["samples_per_s"]) for a, b in zip(ours, theirs, strict=True)]
    print(
        f"\nThe same two epochs ran at {min(speed):.2f}-{max(speed):.2f}x session 31's samples per second on this "
        "session's machine (same CPU type, other load): wall times below are not comparable across sessions."
    )


def repeat_check(here: Path, heading: str, check: str, reference: Path, config: str) -> None:
    """A later session's check that its code still trains a committed run's first epochs field for field
    (timings and the test reach aside). `here / check` and `reference` hold the log.csv files;
    `config`: what the check trained, as the rule names it; an empty `heading` continues the section above."""
    ours, _, fields, same = compare_logs(here / check, reference)
    print(f"\n## {heading}\n" if heading else "")
    print(
        f"`{check}/log.csv` ({config}, seed 0, `--epochs {len(ours)}`) against "
        f"`{reference.relative_to(RESULTS)}/log.csv`, {len(fields)} fields a row: "
        + ("**identical**." if same else "**different** (rules.md says what follows).")
    )


def paired_table(pairs: list[tuple[dict, dict]]) -> None:
    """The "Paired with the same seeds" section: one row per (trial draw, shipped draw) of a seed."""
    print("\n## Paired with the same seeds\n")
    print("| seed | b-d trial / shipped | corridor trial / shipped | b-e trial / shipped | b-e difference |")
    print("|---|---|---|---|---|")
    for t, s in pairs:
        print(
            f"| {t['seed']} | {t['bd']:.3f} / {s['bd']:.3f} | {t['ar'][3]:.3f} / {s['ar'][3]:.3f} "
            f"| {t['be']:.3f} / {s['be']:.3f} | {t['be'] - s['be']:+.3f} |"
        )


def summarize(here: Path, heading: str, trial_glob: str, trial_label: str, checks: tuple = ()) -> None:
    """Print a session's summary.md: its pairing check, its trial's draws (`here/<trial_glob>` run folders
    with an evaluation), the shipped config's AMD draws, the pairs by seed and the rule's verdict.
    `checks`: later sessions' `repeat_check` arguments after `here`, printed after the pairing check."""
    print(f"# {heading}\n")
    print(
        "Generated by `summarize.py` from the committed run folders (rule: `rules.md`). Table II's protocol:"
    )
    print(
        "50 episodes, sampled, seeds 0-49; b-d = circle1 / circle2 / cross, b-e = with the corridor. AMD EPYC."
    )
    pairing_check(here)
    for args in checks:
        repeat_check(here, *args)
    trial = evaluated(here, trial_glob)
    shipped = {d["seed"]: d for d in (draw(r) for r in AMD_SHIPPED)}
    print("\n## Draws")
    table(trial_label, trial)
    table("shipped config, AMD EPYC (sessions 31, 33, 34)", list(shipped.values()))
    pairs = [(t, shipped[t["seed"]]) for t in trial if t["seed"] in shipped]
    if not pairs:
        return
    paired_table(pairs)
    gain = statistics.mean(t["be"] - s["be"] for t, s in pairs)
    bd = statistics.mean(t["bd"] - s["bd"] for t, s in pairs)
    passed = sum(t["ar"][3] >= CORRIDOR_PASS for t, _ in pairs)
    if gain >= 0.05 and passed >= 2:
        verdict = "**promising**"
    elif gain < 0.02 and passed <= 1:
        verdict = "**no gain**"
    else:
        verdict = "**unclear**"
    print(
        f"\nmean paired b-e difference {gain:+.3f}, b-d {bd:+.3f}; corridor >= {CORRIDOR_PASS} in {passed} of "
        f"{len(pairs)} trial draws. Rule: {verdict}."
    )
    if len(pairs) > 1:
        diffs = [t["be"] - s["be"] for t, s in pairs]
        sd = statistics.stdev(diffs)
        print(
            f"\nSpread (not part of the rule): the paired b-e differences have sd {sd:.3f}, so the mean is "
            f"{gain / (sd / len(diffs) ** 0.5):.1f} standard errors from 0 over {len(diffs)} pairs."
        )


def slope_panel(
    ax, pairs: list[tuple[int, float, float]], fresh: set, title: str, labels: tuple[str, str]
) -> None:
    """One panel of a paired figure on a matplotlib `ax`: per (seed, shipped value, trial value) a line from the
    shipped draw (grey, x=0) to the trial's (x=1), green where the trial is higher, red elsewhere; the trial's
    marker hollow for the seeds in `fresh`. `labels`: the two x tick labels."""
    for seed, before, after in pairs:
        colour = "tab:green" if after > before else "tab:red"
        ax.plot([0, 1], [before, after], color=colour, alpha=0.6)
        face = "none" if seed in fresh else colour
        ax.scatter([1], [after], facecolors=face, edgecolors=colour, zorder=3)
        ax.scatter([0], [before], color="grey", zorder=3)
        ax.annotate(f"s{seed}", (1.03, after), fontsize=7, va="center")
    ax.set_xticks([0, 1], labels)
    ax.set_xlim(-0.3, 1.3)
    ax.set_title(title)
