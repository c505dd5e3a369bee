"""Session 16's sampled-action measurement: the rule's Aav check, README's Table II, the cross-CPU check.

Usage (repository root): python benchmarks/results/session16-sampled/summarize.py
Reads results/table2/table2.json (`lognav reproduce --sampled`, this session), results/table2-mean/
table2.json (the mean-action table of session 15, AMD EPYC) and mean-on-intel/table2.json (the same
command as the latter, re-run this session on an Intel Xeon). results/table2/ has been re-made at every
re-ship since, so today this prints the shipped set's numbers, not session 16's `summary.md` (the one
summary tests/test_results_summaries.py does not regenerate).
"""

import json
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "session12-retrain"))
from compare_tables import ENV_NAMES, key, table  # noqa: E402

from lognav.eval.report import fmt, markdown  # noqa: E402


def load(p):
    return json.loads(Path(p).read_text())


def pooled(doc):
    """Table II's rows: Env. a pooled, b-e as they are."""
    return [r for r in doc["rows"] if r["env"] != "Env. a" or "+" in r["scenario"]]


def learned(rows):
    return [r for r in rows if not r["note"]]


def aav_check(sampled, mean) -> list[str]:
    s = [r["Aav"] for r in learned(pooled(sampled))]
    m = [r["Aav"] for r in learned(pooled(mean))]
    p = [r["paper_Aav"] for r in learned(pooled(sampled))]
    ms, mm, mp = (sum(v) / len(v) for v in (s, m, p))
    verdict = abs(ms - mp) <= 0.10 and abs(ms - mp) < abs(mm - mp)
    return [
        f"Aav over the {len(s)} learned cells: sampled {ms:.3f}, mean action {mm:.3f}, paper {mp:.3f} rad/s",
        f"rule 1 (sampled within 0.10 of the paper's and closer than the mean action's): {verdict}",
    ]


def aav_arrived_table(doc) -> str:
    rows = pooled(doc)
    methods = list(dict.fromkeys(r["method"] for r in rows))
    out = []
    for env in ENV_NAMES:
        group = {r["method"]: r for r in rows if r["env"] == env}
        vals = [group[m]["Aav_arrived"] for m in methods if not group[m]["note"]]
        best = min(v for v in vals if v is not None and not math.isnan(v))
        cells = []
        for m in methods:
            r = group[m]
            c = f"{fmt(r['Aav_arrived'])} ({fmt(r['Aav'])})"
            cells.append(f"**{c}**" if not r["note"] and r["Aav_arrived"] == best else c)
        out.append([env.split()[-1], *cells])
    return markdown(["Env.", *methods], out)


def cross_cpu(amd, intel) -> list[str]:
    ref = {key(r): r for r in amd["rows"]}
    same = {True: 0, False: 0}
    orca_same, worst = True, (0.0, "")
    for r in intel["rows"]:
        a = ref[key(r)]
        equal = json.dumps(r) == json.dumps(a)
        if r["note"]:
            orca_same &= equal
            continue
        same[equal] += 1
        if abs(r["Ar"] - a["Ar"]) > worst[0]:
            worst = (
                abs(r["Ar"] - a["Ar"]),
                f"{r['scenario']} {r['method']}: {a['Ar']:.3f} AMD, {r['Ar']:.3f} Intel",
            )
    return [
        f"mean-action table, Intel vs AMD: ORCA rows identical: {orca_same}; learned rows identical in every "
        f"field: {same[True]} of {same[True] + same[False]}; largest Ar difference {worst[0]:.3f} ({worst[1]})"
    ]


if __name__ == "__main__":
    sampled = load("results/table2/table2.json")
    mean = load("results/table2-mean/table2.json")
    intel = load(HERE / "mean-on-intel" / "table2.json")
    print("\n".join(aav_check(sampled, mean)), end="\n\n")
    print(table(sampled, mean, "Ar mean action"), end="\n\n")
    print("Aav arrived (Aav) with sampled actions; bold: lowest Aav arrived among learned policies\n")
    print(aav_arrived_table(sampled), end="\n\n")
    print("\n".join(cross_cpu(mean, intel)))
