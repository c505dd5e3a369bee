"""README's Table II from `lognav reproduce` output: one row per Env. and method, ours beside the paper's.

    python benchmarks/readme_table2.py results/table2/table2.json results/table2-mean/table2.json \
        results/table2-guard/table2.json

prints the three Markdown tables README.md shows under "Shipped models and Table II": Table II (the
sampled table's pooled rows, Ar with the half-width of its 95 % interval, the mean-action Ar last; bold:
the best learned policy per Env. on Ar, highest, and Aav, lowest), the Aav table (Aav over arrived robots,
Aav in brackets) and, given the guarded table, Ar without -> with the safety guard. ORCA is not ranked.
tests/test_benchmarks.py checks that README.md holds exactly what this prints for the committed results.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from lognav.eval.paper import ENVS
from lognav.eval.report import ar_cell, fmt, markdown

ENV_LABELS = {
    "a": "a (crowd + narrow, Comb2)",
    "b": "b (circle1, Comb1)",
    "c": "c (circle2, Comb1)",
    "d": "d (cross, Comb1)",
    "e": "e (corridor, Comb1)",
}
"""README's first column, per Table II environment."""

HEADERS = [
    "Env.",
    "method",
    "Ar ± 95 %",
    "paper Ar",
    "Aav",
    "paper Aav",
    "Atd",
    "paper Atd",
    "Ar mean action",
]
ORCA = "ORCA (privileged)"


def pooled_rows(doc: dict) -> dict[tuple[str, str], dict]:
    """{(env key, method label): row} for the rows Table II reports (Env. a pooled, b-e whole)."""
    out = {}
    for key, env in ENVS.items():
        scenario = "+".join(env["scenarios"])
        for r in doc["rows"]:
            if r["env"] == f"Env. {key}" and r["scenario"] == scenario:
                out[(key, r["method"])] = r
    return out


def _bold(text: str, on: bool) -> str:
    return f"**{text}**" if on else text


def readme_table(sampled: dict, mean: dict) -> str:
    """The Markdown table from a sampled-action and a mean-action `table2.json` (as dicts)."""
    rows_s, rows_m = pooled_rows(sampled), pooled_rows(mean)
    lines = []
    for key in ENVS:
        methods = [m for (k, m) in rows_s if k == key]
        learned = [rows_s[(key, m)] for m in methods if m != ORCA and rows_s[(key, m)]["Ar"] is not None]
        best_ar = max((r["Ar"] for r in learned), default=None)
        best_aav = min((r["Aav"] for r in learned), default=None)
        for i, m in enumerate(methods):
            r, rm = rows_s[(key, m)], rows_m.get((key, m))
            ranked = m != ORCA and r["Ar"] is not None
            cells = [
                ENV_LABELS[key] if i == 0 else "",
                m,
                _bold(ar_cell(r["Ar"], r["Ar_se"]), ranked and r["Ar"] == best_ar),
                fmt(r["paper_Ar"]),
                _bold(fmt(r["Aav"]), ranked and r["Aav"] == best_aav),
                f"{r['paper_Aav']:g}" if r["paper_Aav"] is not None else "-",
                fmt(r["Atd"], 2),
                fmt(r["paper_Atd"]),
                fmt(rm["Ar"]) if rm is not None else "-",
            ]
            lines.append(cells)
    return markdown(HEADERS, lines)


def _learned_methods(rows: dict) -> list[str]:
    return list(dict.fromkeys(m for (_, m) in rows if m != ORCA))


def aav_table(sampled: dict) -> str:
    """README's Aav table: per Env., `Aav arrived (Aav)` for each method; bold: lowest learned Aav arrived."""
    rows = pooled_rows(sampled)
    methods = _learned_methods(rows)
    lines = []
    for key in ENVS:
        best = min(rows[(key, m)]["Aav_arrived"] for m in methods)
        cells = [
            _bold(
                f"{fmt(rows[(key, m)]['Aav_arrived'])} ({fmt(rows[(key, m)]['Aav'])})",
                m != ORCA and rows[(key, m)]["Aav_arrived"] == best,
            )
            for m in [*methods, ORCA]
        ]
        lines.append([key, *cells])
    return markdown(["Env.", *methods, ORCA], lines)


def guard_table(sampled: dict, guarded: dict) -> str:
    """README's guard table: per Env., each learned method's Ar without -> with the guard (bold: the best
    guarded Ar), and the paper's log map."""
    rows_s, rows_g = pooled_rows(sampled), pooled_rows(guarded)
    methods = _learned_methods(rows_s)
    labels = [m.replace("logarithmic map", "log map") for m in methods]
    lines = []
    for key in ENVS:
        with_guard = {m: rows_g[(key, f"{m} + guard")]["Ar"] for m in methods}
        best = max(with_guard.values())
        cells = [
            f"{fmt(rows_s[(key, m)]['Ar'])} -> " + _bold(fmt(with_guard[m]), with_guard[m] == best)
            for m in methods
        ]
        lines.append([key, *cells, fmt(rows_s[(key, methods[-1])]["paper_Ar"])])
    return markdown(["Env.", *labels, "paper's log map"], lines)


def main(argv: list[str]) -> int:
    if len(argv) not in (2, 3):
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print("usage: readme_table2.py SAMPLED_JSON MEAN_JSON [GUARD_JSON]", file=sys.stderr)
        return 2
    docs = [json.loads(Path(p).read_text()) for p in argv]
    print(readme_table(docs[0], docs[1]), aav_table(docs[0]), sep="\n\n")
    if len(docs) == 3:
        print("\n" + guard_table(docs[0], docs[2]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
