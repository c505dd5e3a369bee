"""Table II without and with the safety guard, side by side (session 25).

    python benchmarks/results/session25-guard/compare.py results/table2/table2.json \
        results/table2-guard/table2.json > benchmarks/results/session25-guard/compare.md

Per environment (Env. a pooled) and learned method: Ar, the collision rate (static + robot + pedestrian)
and the timeout rate, first table -> second, and the paper's Ar. Both tables must come from `lognav
reproduce` with the same episodes, seed and action mode, the second with `--guard` (the first may be an
earlier guarded table: collision-only/table2.json is the guard before its reach cap).
"""

from __future__ import annotations

import json
import sys

METHODS = ("sensor-level", "map-based", "angular map", "logarithmic map")
POOLED = {"Env. a": "env_a_crowd+env_a_narrow"}


def env_rows(table: dict) -> dict[tuple[str, str], dict]:
    """`(env, method) -> row` for the pooled / single-scenario rows; the guard's " + guard" label dropped."""
    out = {}
    for r in table["rows"]:
        if r["env"] in POOLED and r["scenario"] != POOLED[r["env"]]:
            continue
        out[(r["env"], r["method"].removesuffix(" + guard"))] = r
    return out


def collided(r: dict) -> float:
    return r["collision_static"] + r["collision_robot"] + r["collision_pedestrian"]


def main(off_path: str, on_path: str) -> None:
    off_t, on_t = json.load(open(off_path)), json.load(open(on_path))
    for key in ("episodes", "seed", "actions"):
        if off_t[key] != on_t[key]:
            raise SystemExit(f"the tables differ in {key}: {off_t[key]} / {on_t[key]}")
    if not on_t.get("guard"):
        raise SystemExit(f"{on_path}: not a guarded table (lognav reproduce --guard); give it second")
    off, on = env_rows(off_t), env_rows(on_t)
    envs = sorted({e for e, _ in off})
    print(f"{off_t['episodes']} episodes per scenario, {off_t['actions']} actions; off -> on\n")
    print("| Env. | method | Ar | collided | timed out | paper Ar |")
    print("|---|---|---|---|---|---|")
    for env in envs:
        for m in (*METHODS, "ORCA (privileged)"):
            a, b = off.get((env, m)), on.get((env, m))
            if a is None or b is None or a["Ar"] is None:
                continue
            paper = "-" if a["paper_Ar"] is None else f"{a['paper_Ar']:.3f}"
            print(
                f"| {env[-1]} | {m} | {a['Ar']:.3f} -> **{b['Ar']:.3f}** | {collided(a):.3f} -> "
                f"{collided(b):.3f} | {a['timeout']:.3f} -> {b['timeout']:.3f} | {paper} |"
            )
    gains = {m: [on[(e, m)]["Ar"] - off[(e, m)]["Ar"] for e in envs] for m in METHODS}
    print(
        "\nMean Ar gain over the five environments: "
        + ", ".join(f"{m} {sum(g) / len(g):+.3f}" for m, g in gains.items())
    )
    best = []
    for env in envs:
        ar = {m: on[(env, m)]["Ar"] for m in METHODS}
        top = max(ar.values())
        best.append(f"{env[-1]} " + " / ".join(m for m, v in ar.items() if v == top) + f" ({top:.3f})")
    print("Best learned policy with the guard: " + "; ".join(best))


if __name__ == "__main__":
    main(*sys.argv[1:3])
