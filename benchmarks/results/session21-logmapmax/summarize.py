"""Env. a and channel contacts of `logmapmax` against the log map, three paired Comb2 seeds (session 21).

Usage (repository root): python benchmarks/results/session21-logmapmax/summarize.py
`logmapmax-comb2_s<S>/` are this session's runs (`lognav train --config
benchmarks/results/session21-logmapmax/logmapmax-comb2.yaml --seed S`, then `lognav eval --policy best.pt
--scenario env_a_crowd env_a_narrow --episodes 50 --sampled --json`). The log map's draws of the same
(`narrow3`) config: seed 0 was the shipped model (`results/table2/table2.json` until session 46,
frozen as `SEED0_TABLE`), seeds 1 and 2 session 19's
(`../session19-logmap360/narrow3-comb2_s{1,2}/`). Channel contacts from `../session18-narrow-hits/
narrow_hits.py` (`hits.md` in each run folder; the log map's seed 0 in `logmap-comb2_s0/`). All trained
and evaluated on the same Intel Xeon. Env. a pools the two halves over robot-episodes, as Table II does.

Then the Comb1 observations (`logmapmax-comb1_s<S>/`, `logmapmax-comb1.yaml`, scenarios circle1 circle2 cross
corridor) beside the log map's draws of the same seeds (`COMB1_BASELINES`, else
`../session16-sampled/seeds/logmap-comb1_s<S>`): seeds 1 and 2 observations, seeds 0 and 3 `rules-comb1.md`.
"""

import json
import re
import statistics
from pathlib import Path

from lognav.eval.paper import METHOD_LABELS, env_a_pooled

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
SEED0_TABLE = (
    "benchmarks/results/session47-reship/session24_set/table2.json"  # the session-24 set, as shipped then
)
SEEDS = (0, 1, 2)
COMB1_BASELINES = {
    0: "benchmarks/results/session17-sampled-test/score/logmap-comb1-es_s0-epoch_0120.json",
    3: "benchmarks/results/session17-sampled-test/logmap-comb1_s3.recovered.json",
}
"""The log map's Comb1 seed 0 and 3 draws on this CPU (session 17; seed 0's epoch-120 checkpoint is its best.pt
under the shipped rule); seeds 1 and 2 are in `../session16-sampled/seeds/`."""


def pooled(rows: dict) -> tuple[float, float, float]:
    """(Env. a, crowd, narrow) Ar from {scenario: metrics}, Env. a over both halves' robot-episodes."""
    return env_a_pooled(rows), rows["env_a_crowd"]["Ar"], rows["env_a_narrow"]["Ar"]


def contacts(hits: Path) -> tuple[float, float, float]:
    """(static, static at 60-90 deg, robot) fractions of env_a_narrow robot-episodes from a hits.md."""
    static = side = robot = 0.0
    for kind, where, frac in re.findall(
        r"^\| (static|robot) \| (bearing [^|]+?) \| ([0-9.]+) \|", hits.read_text(), re.M
    ):
        if kind == "static":
            static += float(frac)
            side += float(frac) if where == "bearing 60-90" else 0.0
        else:
            robot += float(frac)
    return static, side, robot


def logmap_draw(seed: int) -> tuple[tuple[float, float, float], Path]:
    if seed == 0:
        table = json.loads((ROOT / SEED0_TABLE).read_text())["rows"]
        rows = {r["scenario"]: r for r in table if r["method"] == METHOD_LABELS["logmap"]}
        return pooled(rows), HERE / "logmap-comb2_s0/hits.md"
    d = ROOT / f"benchmarks/results/session19-logmap360/narrow3-comb2_s{seed}"
    return pooled(json.loads((d / "eval_sampled_50ep.json").read_text())), d / "hits.md"


def main() -> None:
    print("| seed | method | Env. a | crowd | narrow | static contacts | at 60-90 deg | robot contacts |")
    print("|---|---|---|---|---|---|---|---|")
    means: dict[str, list[float]] = {"logmap": [], "logmapmax": []}
    for seed in SEEDS:
        run = HERE / f"logmapmax-comb2_s{seed}"
        for name, (score, hits) in (
            ("logmap", logmap_draw(seed)),
            (
                "logmapmax",
                (pooled(json.loads((run / "eval_sampled_50ep.json").read_text())), run / "hits.md"),
            ),
        ):
            means[name].append(score[0])
            c = contacts(hits)
            print(
                f"| {seed} | {name} | {score[0]:.3f} | {score[1]:.3f} | {score[2]:.3f} | "
                + " | ".join(f"{v:.3f}" for v in c)
                + " |"
            )
    diff = [b - a for a, b in zip(means["logmap"], means["logmapmax"], strict=True)]
    base, trial = statistics.mean(means["logmap"]), statistics.mean(means["logmapmax"])
    paired = ", ".join(f"{d:+.3f}" for d in diff)
    print()
    print(f"mean Env. a: logmap {base:.3f}, logmapmax {trial:.3f}; paired differences {paired}")
    print(f"(mean {statistics.mean(diff):+.3f}, sd {statistics.stdev(diff):.3f})")


def comb1() -> None:
    scenarios = ("circle1", "circle2", "cross", "corridor")
    print()
    print("| seed | method | circle1 | circle2 | cross | corridor | b-e mean | b-d mean |")
    print("|---|---|---|---|---|---|---|---|")
    gains = []
    for seed in (1, 2, 0, 3):
        trial = HERE / f"logmapmax-comb1_s{seed}/eval_sampled_50ep.json"
        if not trial.exists():
            continue
        base = ROOT / f"benchmarks/results/session16-sampled/seeds/logmap-comb1_s{seed}.sampled.json"
        if seed in COMB1_BASELINES:
            base = ROOT / COMB1_BASELINES[seed]
        bd = []
        for name, path in (("logmap", base), ("logmapmax", trial)):
            ar = [json.loads(path.read_text())[sc]["Ar"] for sc in scenarios]
            cells = " | ".join(f"{v:.3f}" for v in ar)
            print(
                f"| {seed} | {name} | {cells} | {statistics.mean(ar):.3f} | {statistics.mean(ar[:3]):.3f} |"
            )
            bd.append(statistics.mean(ar[:3]))
        gains.append(bd[1] - bd[0])
    print()
    print(
        "paired b-d gains (seeds 1, 2, 0, 3): "
        + ", ".join(f"{g:+.3f}" for g in gains)
        + f" (mean {statistics.mean(gains):+.3f})"
    )


if __name__ == "__main__":
    main()
    comb1()
