"""Env. b-e over seed draws of the four Comb1 methods under the `crowd_walls12` recipe (session 24, rules.md).

Usage (repository root): python benchmarks/results/session24-comb1-seeds/summarize.py [--plot] > \
    benchmarks/results/session24-comb1-seeds/summary.md
(`--plot` also writes seed_spread.png here.)
Seed 0 of every method was the shipped model (`results/table2/table2.json` until session 46,
frozen as `SEED0_TABLE`, sampled). The baselines' seeds 1
and 2 are this session's (`<method>-comb1_s<S>/eval_sampled_50ep.json`, from `lognav train --config
configs/<method>-comb1.yaml --seed S` and `lognav eval --policy best.pt --scenario circle1 circle2 cross
corridor --episodes 50 --sampled --json`). The log map's seeds 1-5 are sessions 22-23's crowd12 runs. All
trained and evaluated on the same Intel Xeon.
"""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

from lognav.eval.paper import METHOD_LABELS, paper_numbers

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
SEED0_TABLE = (
    "benchmarks/results/session47-reship/session24_set/table2.json"  # the session-24 set, as shipped then
)
SCENARIOS = ("circle1", "circle2", "cross", "corridor")
ENV_LETTERS = ("b", "c", "d", "e")
LOGMAP_SEEDS = {
    **{
        s: ROOT / f"benchmarks/results/session22-crowd12/crowd12-comb1_s{s}/eval_sampled_50ep.json"
        for s in (1, 2, 3)
    },
    **{
        s: ROOT / f"benchmarks/results/session23-crowd12-confirm/crowd12-comb1_s{s}/eval_sampled_50ep.json"
        for s in (4, 5)
    },
}


def draws(method: str) -> dict[int, list[float]]:
    """{seed: [circle1, circle2, cross, corridor] Ar} for the seeds measured so far; seed 0 from Table II."""
    table = json.loads((ROOT / SEED0_TABLE).read_text())["rows"]
    by_scenario = {r["scenario"]: r["Ar"] for r in table if r["method"] == METHOD_LABELS[method]}
    out = {0: [by_scenario[s] for s in SCENARIOS]}
    paths = (
        LOGMAP_SEEDS
        if method == "logmap"
        else {s: HERE / f"{method}-comb1_s{s}/eval_sampled_50ep.json" for s in (1, 2)}
    )
    for seed, path in paths.items():
        if path.is_file():
            data = json.loads(path.read_text())
            out[seed] = [data[s]["Ar"] for s in SCENARIOS]
    return out


def mean_sd(values: list[float]) -> tuple[float, float]:
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else float("nan"))


def cell(values: list[float]) -> str:
    m, sd = mean_sd(values)
    return f"{m:.3f} ({sd:.3f})"


def row(label: str, d: dict[int, list[float]]) -> tuple[str, dict[str, tuple[float, float]]]:
    """A markdown row (per environment mean (sd), b-d and b-e means, the draws' b-e means) and the stats."""
    ars = list(d.values())
    cols = [*zip(*ars, strict=True)]
    bd = [statistics.mean(a[:3]) for a in ars]
    be = [statistics.mean(a) for a in ars]
    seeds = " / ".join(f"{statistics.mean(d[s]):.3f}" for s in sorted(d))
    text = (
        f"| {label} | {len(d)} | "
        + " | ".join(cell(list(c)) for c in cols)
        + f" | {cell(bd)} | {cell(be)} | {seeds} |"
    )
    return text, {"corridor": mean_sd(list(cols[3])), "b-e": mean_sd(be)}


def verdict(ours: tuple[float, float], ref: tuple[float, float]) -> str:
    """rules.md: above / level with / below, where level means |difference of means| < the larger sd."""
    diff = ours[0] - ref[0]
    if not (ours[1] == ours[1] and ref[1] == ref[1]):  # nan: one draw has no sd
        return f"not judged, one draw ({diff:+.3f})"
    sd = max(ours[1], ref[1])
    word = "level with" if abs(diff) < sd else ("above" if diff > 0 else "below")
    return f"{word} ({diff:+.3f}; larger sd {sd:.3f})"


def plot(runs: dict[str, dict[int, list[float]]], path: Path) -> None:
    """Per environment one group of bars: each method's seed mean (outline) and its draws (dots, seed 0 a
    star: the shipped model), with the paper's log map as a dashed line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9.5, 3.6))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    width = 0.2
    for j, env in enumerate(ENV_LETTERS):
        for i, (method, d) in enumerate(runs.items()):
            x = j + (i - 1.5) * width
            ar = [v[j] for v in d.values()]
            label = f"{METHOD_LABELS[method]} ({len(d)} draws)" if j == 0 else None
            ax.bar(x, statistics.mean(ar), width * 0.9, fill=False, edgecolor=colors[i], label=label)
            ax.plot([x] * (len(ar) - 1), ar[1:], "o", ms=4, color=colors[i])
            ax.plot([x], ar[:1], "*", ms=9, color=colors[i])
        paper = paper_numbers(env, "logmap")["Ar"]
        ax.plot(
            [j - 2 * width, j + 2 * width],
            [paper] * 2,
            "k--",
            lw=1,
            label="paper's log map" if j == 0 else None,
        )
    ax.set_xticks(
        range(len(ENV_LETTERS)), [f"Env. {e} ({sc})" for e, sc in zip(ENV_LETTERS, SCENARIOS, strict=True)]
    )
    ax.set(
        ylabel="Ar (sampled, 50 episodes)",
        ylim=(0, 1.02),
        title="Comb1 under crowd_walls12: training seeds (dots; star = seed 0, shipped), mean (bars)",
    )
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> None:
    print(
        "| method | draws | circle1 | circle2 | cross | corridor | b-d mean | b-e mean | b-e per seed (0, 1, ...) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    stats = {}
    log_all = draws("logmap")
    log_012 = {s: v for s, v in log_all.items() if s <= 2}
    for label, d in (("logarithmic map, seeds 0-5", log_all), ("logarithmic map, seeds 0-2", log_012)):
        text, stats[label] = row(label, d)
        print(text)
    for method in ("gridmap", "sensor", "angular"):
        text, stats[method] = row(METHOD_LABELS[method], draws(method))
        print(text)
    print()
    if "--plot" in sys.argv[1:]:
        plot({m: draws(m) for m in ("sensor", "gridmap", "angular", "logmap")}, HERE / "seed_spread.png")
    for method in ("gridmap", "sensor", "angular"):
        for ref in ("logarithmic map, seeds 0-5", "logarithmic map, seeds 0-2"):
            for key in ("b-e", "corridor"):
                print(
                    f"- {METHOD_LABELS[method]}'s {key} mean against the {ref}'s: "
                    f"{verdict(stats[method][key], stats[ref][key])}"
                )


if __name__ == "__main__":
    main()
