"""Seed draws of the log-map recipes under both test protocols (session 16).

Usage (repository root): python benchmarks/results/session16-sampled/seeds.py
Seed 0 is the shipped model (results/table2/ sampled, results/table2-mean/ mean action); seeds 1 and 2
were trained this session on an Intel Xeon (`lognav train --config configs/logmap-<combo>.yaml --seed S`)
and evaluated with `lognav eval --episodes 50 [--sampled]`: seeds/<name>_s<S>.<sampled|mean>.json.
"""

import json
import statistics
from pathlib import Path

from lognav.eval.report import markdown

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
SCEN = {"comb1": ["circle1", "circle2", "cross", "corridor"], "comb2": ["env_a_crowd", "env_a_narrow"]}
LABEL = {"circle1": "b", "circle2": "c", "cross": "d", "corridor": "e"}


def shipped(combo: str, protocol: str) -> dict:
    """Seed 0: the shipped model's per-scenario rows (and Env. a pooled) from the committed tables."""
    table = ROOT / ("results/table2" if protocol == "sampled" else "results/table2-mean") / "table2.json"
    rows = json.loads(table.read_text())["rows"]
    out = {}
    for r in rows:
        if r["method"] != "logarithmic map":
            continue
        if r["scenario"] in SCEN[combo] or (combo == "comb2" and "+" in r["scenario"]):
            out["Env. a" if "+" in r["scenario"] else r["scenario"]] = r
    return out


def drawn(combo: str, seed: int, protocol: str) -> dict | None:
    p = HERE / "seeds" / f"logmap-{combo}_s{seed}.{protocol}.json"
    if not p.is_file():
        return None
    d = json.loads(p.read_text())
    if combo == "comb2":  # pool Env. a as Table II does: robot-episode weighted
        n = sum(d[s]["n_robot_episodes"] for s in SCEN[combo])
        d["Env. a"] = {"Ar": sum(d[s]["Ar"] * d[s]["n_robot_episodes"] for s in SCEN[combo]) / n}
    return d


def cols(combo: str) -> list[str]:
    return ["Env. a", *SCEN[combo]] if combo == "comb2" else SCEN[combo]


def table(combo: str) -> str:
    rows, means = [], {}
    for protocol in ("sampled", "mean"):
        for seed in (0, 1, 2):
            d = shipped(combo, protocol) if seed == 0 else drawn(combo, seed, protocol)
            if d is None:
                continue
            vals = [d[c]["Ar"] for c in cols(combo)]
            means.setdefault(protocol, []).append(vals)
            extra = [f"{sum(vals) / len(vals):.3f}"] if combo == "comb1" else []
            rows.append([protocol, str(seed), *(f"{v:.3f}" for v in vals), *extra])
        if len(means.get(protocol, [])) > 1:
            per = list(zip(*means[protocol], strict=True))
            cells = [f"{statistics.mean(v):.3f} ({statistics.stdev(v):.3f})" for v in per]
            extra = []
            if combo == "comb1":
                be = [sum(v) / len(v) for v in means[protocol]]
                extra = [f"{statistics.mean(be):.3f} ({statistics.stdev(be):.3f})"]
            rows.append([f"**{protocol}: mean (sd)**", f"{len(per[0])} seeds", *cells, *extra])
    heads = [f"{LABEL.get(c, c)} {c}" if c in LABEL else c for c in cols(combo)]
    return markdown(["actions", "seed", *heads, *(["b-e mean"] if combo == "comb1" else [])], rows)


if __name__ == "__main__":
    for combo in ("comb1", "comb2"):
        print(f"logmap-{combo}, Ar over 50 episodes\n")
        print(table(combo), end="\n\n")
