"""Table II's Comb1 half (Env. b-e) over three training seeds of the shipped recipe, per method.

Each method's seed 0 is its shipped model (read from a `lognav reproduce` table2.json); seeds 1 and 2 are
retrains of the same config with `--seed 1` / `--seed 2` (their best.pt, `lognav eval --episodes 50
--json`). Every run uses the same recipe (configs/<method>-comb1.yaml, the learning-rate step included) on
the same CPU type, so the spread is the seed's alone.

It also pairs runs with and without the learning-rate step (`lr_step_epoch: 60`): the two runs of a pair
share config and seed and are the same computation up to epoch 60 (checked on their logs), so their
difference is the step's effect on that seed.

Usage: python seed_table.py TABLE2_JSON
Prints, per environment and method, Ar and Aav as mean and sample sd over the seeds with the three values,
then the b-e mean of Ar per seed, then the step's paired effect per method and each method's b-e mean under
both recipes (this CPU), and writes `seed_spread.png` (each seed a dot, the paper's log map a dash).
"""

import csv
import json
import statistics
import sys
from pathlib import Path

from lognav.eval.paper import ENVS as PAPER_ENVS
from lognav.eval.paper import METHOD_LABELS as PAPER_LABELS
from lognav.eval.paper import TABLE_II
from lognav.eval.report import fmt, markdown
from lognav.train.trainer import TIMING_FIELDS as TIMING

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
METHOD_LABELS = {m: PAPER_LABELS[m] for m in ("logmap", "gridmap", "sensor", "angular")}  # table order
SEEDS_1_2 = {  # seeds 1 and 2 of each method's recipe: eval_50ep.json
    "logmap": [RESULTS / "session11-trials/lrstep60-s1", RESULTS / "session11-trials/lrstep60-s2"],
    "gridmap": [RESULTS / "session12-retrain/gridmap-step-s1", RESULTS / "session12-retrain/gridmap-step-s2"],
    "sensor": [HERE / "sensor-s1", HERE / "sensor-s2"],
    "angular": [HERE / "angular-s1", HERE / "angular-s2"],
}
NO_STEP = {  # the same method and seed without the step, per seed 0 / 1 / 2 (None: not run)
    "logmap": [
        RESULTS / "session9-trials/retrain-s0",
        RESULTS / "session9-trials/retrain-s1",
        RESULTS / "session8-trials/base-s2",
    ],
    "gridmap": [None, RESULTS / "session8-trials/gridmap-s1", RESULTS / "session8-trials/gridmap-s2"],
    "sensor": [None, HERE / "nostep-sensor-s1", HERE / "nostep-sensor-s2"],
    "angular": [
        RESULTS / "session9-trials/angular-retrain-s0",
        HERE / "nostep-angular-s1",
        HERE / "nostep-angular-s2",
    ],
}
WITH_STEP_LOGS = {  # the stepped run's training log, per seed 0 / 1 / 2
    "logmap": [RESULTS / f"session11-trials/lrstep60-s{i}/log.csv" for i in range(3)],
    "gridmap": [None] + [RESULTS / f"session12-retrain/gridmap-step-s{i}/log.csv" for i in (1, 2)],
    "sensor": [None] + [HERE / f"sensor-s{i}/log.csv" for i in (1, 2)],
    "angular": [RESULTS.parent.parent / "models/angular-comb1.csv"]
    + [HERE / f"angular-s{i}/log.csv" for i in (1, 2)],
}
ENVS = {PAPER_ENVS[e]["scenarios"][0]: e for e in "bcde"}  # scenario -> Table II environment
PAPER_LOGMAP_AR = {sc: TABLE_II[e]["logmap"][0] for sc, e in ENVS.items()}


def seeds(table2: dict, method: str) -> list[dict]:
    """`[{scenario: {"Ar", "Aav"}}]` for seeds 0, 1, 2 of `method`'s Comb1 recipe."""
    label = METHOD_LABELS[method]
    shipped = {r["scenario"]: r for r in table2["rows"] if r["method"] == label and r["scenario"] in ENVS}
    out = [shipped]
    for d in SEEDS_1_2[method]:
        out.append(json.loads((d / "eval_50ep.json").read_text()))
    return out


def be_mean(result: dict) -> float:
    """Mean Ar over Env. b-e of one run's `{scenario: {"Ar", ...}}`."""
    return statistics.mean(result[sc]["Ar"] for sc in ENVS)


def no_step_runs(method: str) -> list[tuple[int, Path, dict]]:
    """`[(seed, run folder, eval_50ep.json)]` of the method's runs without the step that exist."""
    return [
        (seed, d, json.loads((d / "eval_50ep.json").read_text()))
        for seed, d in enumerate(NO_STEP[method])
        if d is not None and (d / "eval_50ep.json").is_file()
    ]


def first_difference(log_a: Path, log_b: Path) -> int | None:
    """The first epoch at which two training logs differ in a non-timing column both have (None: equal
    throughout; logs before session 10 lack `bound`)."""
    with open(log_a, newline="") as fa, open(log_b, newline="") as fb:
        for ra, rb in zip(csv.DictReader(fa), csv.DictReader(fb), strict=False):
            if any(ra[k] != rb[k] for k in ra.keys() & rb.keys() if k not in TIMING):
                return int(ra["epoch"])
    return None


def mean_sd(values: list[float]) -> str:
    return f"{fmt(statistics.mean(values))} ± {fmt(statistics.stdev(values), 2)}"


def plot(runs: dict[str, list[dict]], path: Path) -> None:
    """One group of four methods per environment: each seed's Ar a dot, the seed mean a bar outline."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9.5, 3.6))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    width = 0.2
    for j, sc in enumerate(ENVS):
        for i, (m, rs) in enumerate(runs.items()):
            x = j + (i - 1.5) * width
            ar = [r[sc]["Ar"] for r in rs]
            ax.bar(
                x,
                statistics.mean(ar),
                width * 0.9,
                fill=False,
                edgecolor=colors[i],
                label=METHOD_LABELS[m] if j == 0 else None,
            )
            ax.plot([x] * len(ar), ar, "o", ms=4, color=colors[i])
        ax.plot(
            [j - 2 * width, j + 2 * width],
            [PAPER_LOGMAP_AR[sc]] * 2,
            "k--",
            lw=1,
            label="paper's log map" if j == 0 else None,
        )
    ax.set_xticks(range(len(ENVS)), [f"{env} ({sc})" for sc, env in ENVS.items()])
    ax.set(
        ylabel="Ar (50 episodes)",
        ylim=(0, 1.02),
        title="Comb1 recipe, three training seeds per method (dots), mean (bars)",
    )
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def main() -> None:
    table2 = json.loads(Path(sys.argv[1]).read_text())
    runs = {m: seeds(table2, m) for m in METHOD_LABELS}
    headers = ["Env.", "method", "Ar mean ± sd", "Ar seeds 0 / 1 / 2", "Aav mean ± sd", "paper log-map Ar"]
    rows = []
    for sc, env in ENVS.items():
        for m, rs in runs.items():
            ar = [r[sc]["Ar"] for r in rs]
            aav = [r[sc]["Aav"] for r in rs]
            paper = fmt(PAPER_LOGMAP_AR[sc]) if m == "logmap" else ""
            rows.append(
                [
                    f"{env} ({sc})",
                    METHOD_LABELS[m],
                    mean_sd(ar),
                    " / ".join(fmt(a) for a in ar),
                    mean_sd(aav),
                    paper,
                ]
            )
    print(markdown(headers, rows))
    print()
    rows = []
    for m, rs in runs.items():
        per_seed = [be_mean(r) for r in rs]
        rows.append([METHOD_LABELS[m], " / ".join(fmt(v) for v in per_seed), mean_sd(per_seed)])
    print(markdown(["method", "b-e mean Ar, seeds 0 / 1 / 2", "mean ± sd"], rows))
    print()
    paired, recipes = [], []
    for m, rs in runs.items():
        base = no_step_runs(m)
        diffs = []
        for seed, d, ev in base:
            split = first_difference(WITH_STEP_LOGS[m][seed], d / "log.csv")
            if split != 61:
                raise SystemExit(f"{m} seed {seed}: the pair's logs first differ at epoch {split}, not 61")
            diffs.append((seed, be_mean(rs[seed]) - be_mean(ev)))
        cells = " / ".join(f"s{seed} {d:+.3f}" for seed, d in diffs)
        mean = f"{statistics.mean(d for _, d in diffs):+.3f}" if diffs else "-"
        paired.append([METHOD_LABELS[m], cells or "-", mean])
        recipes.append(
            [
                METHOD_LABELS[m],
                f"{fmt(statistics.mean(be_mean(r) for r in rs))} ({len(rs)} seeds)",
                f"{fmt(statistics.mean(be_mean(ev) for _, _, ev in base))} ({len(base)} seeds)",
            ]
        )
    print(markdown(["method", "step's paired effect on the b-e mean Ar, per seed", "mean"], paired))
    print()
    print(markdown(["method", "b-e mean Ar with the step", "without the step"], recipes))
    plot(runs, HERE / "seed_spread.png")


if __name__ == "__main__":
    main()
