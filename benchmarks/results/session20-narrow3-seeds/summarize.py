"""Env. a over seed draws of the four Comb2 methods under the `narrow3` recipe (session 20).

Usage (repository root): python benchmarks/results/session20-narrow3-seeds/summarize.py
Seed 0 of every method was the shipped model (`results/table2/table2.json` until session 46,
frozen as `SEED0_TABLE`, sampled). The log map's seeds
1 and 2 are session 19's rule runs (`../session19-logmap360/narrow3-comb2_s{1,2}/eval_sampled_50ep.json`);
the other methods' are this session's (`<method>_s<S>.sampled.json`, from `lognav train --config
configs/<method>-comb2.yaml --seed S` and `lognav eval --policy best.pt --scenario env_a_crowd env_a_narrow
--episodes 50 --sampled --json`). All trained and evaluated on the same Intel Xeon.
Env. a pools the two halves over robot-episodes, as Table II does.
"""

import json
import statistics
from pathlib import Path

from lognav.eval.paper import METHOD_LABELS, env_a_pooled

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
SEED0_TABLE = (
    "benchmarks/results/session47-reship/session24_set/table2.json"  # the session-24 set, as shipped then
)


def pooled(rows: dict) -> tuple[float, float, float]:
    """(Env. a, crowd, narrow) Ar from {scenario: metrics}; Env. a over both halves' robot-episodes, as
    `lognav reproduce` pools it."""
    return env_a_pooled(rows), rows["env_a_crowd"]["Ar"], rows["env_a_narrow"]["Ar"]


def draws(method: str) -> dict[int, tuple[float, float, float]]:
    """{seed: (Env. a, crowd, narrow)} for the seeds measured so far."""
    table = json.loads((ROOT / SEED0_TABLE).read_text())["rows"]
    out = {0: pooled({r["scenario"]: r for r in table if r["method"] == METHOD_LABELS[method]})}
    for seed in (1, 2):
        if method == "logmap":
            path = (
                ROOT / f"benchmarks/results/session19-logmap360/narrow3-comb2_s{seed}/eval_sampled_50ep.json"
            )
        else:
            path = HERE / f"{method}_s{seed}.sampled.json"
        if path.is_file():
            out[seed] = pooled(json.loads(path.read_text()))
    return out


def main() -> None:
    print(
        "| method | seed 0 (shipped) | seed 1 | seed 2 | mean (sd) | crowd half, mean | narrow half, mean |"
    )
    print("|---|---|---|---|---|---|---|")
    for method in ("logmap", "sensor", "angular", "gridmap"):
        d = draws(method)
        cells = [f"{d[s][0]:.3f}" if s in d else "-" for s in (0, 1, 2)]
        env_a = [v[0] for v in d.values()]
        sd = f"{statistics.stdev(env_a):.3f}" if len(env_a) > 1 else "-"
        crowd = statistics.mean(v[1] for v in d.values())
        narrow = statistics.mean(v[2] for v in d.values())
        print(
            f"| {METHOD_LABELS[method]} | {' | '.join(cells)} | {statistics.mean(env_a):.3f} ({sd}) "
            f"| {crowd:.3f} | {narrow:.3f} |"
        )


if __name__ == "__main__":
    main()
