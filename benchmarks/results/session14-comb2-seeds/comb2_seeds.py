"""Env. a over training seeds of the Comb2 recipes (Table II has one draw per method: seed 0).

Seed 0 of each method is its shipped model, read from a `lognav reproduce` table2.json; the other seeds are
retrains of `configs/<method>-comb2.yaml --seed N` on the same CPU type, each best.pt evaluated with
`lognav eval --episodes 50 --json` on env_a_crowd and env_a_narrow (`<method>-s<N>/eval_a_50ep.json`); the
log map's also on Env. b-e (`logmap-s<N>/eval_50ep.json`).

Usage: python comb2_seeds.py TABLE2_JSON
Prints Env. a (pooled as in Table II, and per half) per method and seed, and the log map's b-e.
"""

import json
import statistics
import sys
from pathlib import Path

from lognav.eval.paper import ENVS, METHOD_LABELS, TABLE_II, env_a_pooled
from lognav.eval.report import markdown

HERE = Path(__file__).resolve().parent
HALVES = ENVS["a"]["scenarios"]  # env_a_crowd, env_a_narrow
BE = tuple(ENVS[e]["scenarios"][0] for e in "bcde")  # circle1, circle2, cross, corridor
SEED0_BE = {"logmap": HERE.parent / "session12-retrain/logmap-comb2_on_b-e_50ep.json"}  # the shipped model


def main(table2_path: str) -> None:
    table2 = json.loads(Path(table2_path).read_text())
    rows, be_rows = [], []
    for method in ("logmap", "sensor", "angular", "gridmap"):
        label = METHOD_LABELS[method]
        shipped = {
            r["scenario"]: r for r in table2["rows"] if r["method"] == label and r["scenario"] in HALVES
        }
        retrains = {d.name.split("-s")[-1]: d for d in sorted(HERE.glob(f"{method}-s*"))}  # seed -> folder
        draws = [(0, shipped)] + [
            (int(seed), json.loads((d / "eval_a_50ep.json").read_text()))
            for seed, d in retrains.items()
            if (d / "eval_a_50ep.json").exists()
        ]
        for seed, r in draws:
            rows.append([label, str(seed), f"{env_a_pooled(r):.3f}"] + [f"{r[h]['Ar']:.3f}" for h in HALVES])
        if len(draws) > 1:
            a = [env_a_pooled(r) for _, r in draws]
            rows.append([label, "mean (sd)", f"{statistics.mean(a):.3f} ({statistics.stdev(a):.3f})", "", ""])
        rows.append([label, "paper", f"{TABLE_II['a'][method][0]:.3f}", "", ""])
        be_runs = [("0", SEED0_BE[method])] if method in SEED0_BE else []
        be_runs += [(seed, d / "eval_50ep.json") for seed, d in retrains.items()]
        for seed, path in be_runs:
            if path.exists():
                r = json.loads(path.read_text())
                be_rows.append(
                    [label, seed]
                    + [f"{r[s]['Ar']:.3f}" for s in BE]
                    + [f"{statistics.mean(r[s]['Ar'] for s in BE):.3f}"]
                )
    print(markdown(["method", "seed", "Env. a (pooled)", *HALVES], rows))
    if be_rows:
        print("\nComb2 models on the Comb1 environments (not Table II's protocol):\n")
        print(markdown(["method", "seed", *BE, "b-e mean"], be_rows))


if __name__ == "__main__":
    main(sys.argv[1])
