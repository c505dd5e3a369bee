"""README's Table II from a new `lognav reproduce` table2.json, with the Ar of a previous one beside it.

Usage: python compare_tables.py NEW/table2.json OLD/table2.json [LABEL]
Prints the markdown table (bold: best learned policy per environment, highest Ar / lowest Aav; Ar with the
half-width of its 95 % interval over episodes where NEW has `Ar_se`, session 13 on), then one line per row:
Ar old -> new, collision and timeout rates old -> new. LABEL names OLD's column (default "Ar session 7").
"""

import json
import sys

from lognav.eval.report import ar_cell, fmt, markdown

ENV_NAMES = {
    "Env. a": "a (crowd + narrow, Comb2)",
    "Env. b": "b (circle1, Comb1)",
    "Env. c": "c (circle2, Comb1)",
    "Env. d": "d (cross, Comb1)",
    "Env. e": "e (corridor, Comb1)",
}


def key(row: dict) -> tuple:
    return row["env"], row["scenario"], row["method"]


def collision(row: dict) -> float:
    return row["collision_static"] + row["collision_robot"] + row["collision_pedestrian"]


def table(new: dict, old: dict, label: str = "Ar session 7") -> str:
    prev = {key(r): r for r in old["rows"]}
    rows = [r for r in new["rows"] if r["env"] != "Env. a" or "+" in r["scenario"]]  # Env. a: combined rows
    ar_head = "Ar ± 95 %" if any(r.get("Ar_se") is not None for r in rows) else "Ar"
    headers = ["Env.", "method", ar_head, "paper Ar", "Aav", "paper Aav", "Atd", "paper Atd", label]
    out = []
    for env, env_label in ENV_NAMES.items():
        group = [r for r in rows if r["env"] == env]
        learned = [r for r in group if not r["note"]]
        best_ar = max(r["Ar"] for r in learned)
        best_aav = min(r["Aav"] for r in learned if r["Aav"] is not None)
        for i, r in enumerate(group):
            ar, aav = ar_cell(r["Ar"], r.get("Ar_se")), fmt(r["Aav"])
            if not r["note"] and r["Ar"] == best_ar:
                ar = f"**{ar}**"
            if not r["note"] and r["Aav"] == best_aav:
                aav = f"**{aav}**"
            paper_aav = "-" if r["paper_Aav"] is None else f"{r['paper_Aav']:g}"
            out.append(
                [
                    env_label if i == 0 else "",
                    r["method"],
                    ar,
                    fmt(r["paper_Ar"]),
                    aav,
                    paper_aav,
                    fmt(r["Atd"], 2),
                    fmt(r["paper_Atd"]),
                    fmt(prev[key(r)]["Ar"]),
                ]
            )
    return markdown(headers, out)


def changes(new: dict, old: dict) -> list[str]:
    prev = {key(r): r for r in old["rows"]}
    out = []
    for r in new["rows"]:
        p = prev[key(r)]
        out.append(
            f"{r['env']:7s} {r['scenario']:26s} {r['method']:18s} {p['Ar']:.3f} -> {r['Ar']:.3f} "
            f"({r['Ar'] - p['Ar']:+.3f})  coll {collision(p):.3f}->{collision(r):.3f} "
            f"timeout {p['timeout']:.3f}->{r['timeout']:.3f}"
        )
    return out


if __name__ == "__main__":
    new, old = (json.load(open(f)) for f in sys.argv[1:3])
    print("\n".join([table(new, old, *sys.argv[3:4]), ""] + changes(new, old)))
