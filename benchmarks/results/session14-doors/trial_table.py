"""The `crowd_doors` trial against the shipped Comb1 log-map recipe, three seeds each (rules.md).

Usage: python trial_table.py
Reads `eval_50ep.json` (`lognav eval --episodes 50 --json` of each run's best.pt on Env. b-e) from the
baseline runs (session 11, `configs/logmap-comb1.yaml` seeds 0-2, this CPU) and from this folder's
`doors-s{0,1,2}/`, prints Ar per environment and seed, the b-e and b-d means, and applies rules.md.
"""

import json
import statistics
from pathlib import Path

from lognav.eval.paper import ENVS as PAPER_ENVS
from lognav.eval.report import markdown

HERE = Path(__file__).resolve().parent
BASELINE = [HERE.parent / f"session11-trials/lrstep60-s{i}" for i in range(3)]
TRIAL = [HERE / f"doors-s{i}" for i in range(3)]
ENVS = {PAPER_ENVS[e]["scenarios"][0]: e for e in "bcde"}  # scenario -> Table II environment
BD = [sc for sc, e in ENVS.items() if e != "e"]


def load(dirs: list[Path]) -> list[dict]:
    """`[{scenario: {"Ar", ...}}]` of the runs evaluated so far."""
    return [json.loads((d / "eval_50ep.json").read_text()) for d in dirs if (d / "eval_50ep.json").exists()]


def mean_ar(result: dict, scenarios) -> float:
    return statistics.mean(result[sc]["Ar"] for sc in scenarios)


def main() -> None:
    arms = {"shipped recipe": load(BASELINE), "crowd_doors": load(TRIAL)}
    rows = []
    for arm, runs in arms.items():
        for seed, r in enumerate(runs):
            rows.append(
                [arm, str(seed)]
                + [f"{r[sc]['Ar']:.3f}" for sc in ENVS]
                + [f"{mean_ar(r, ENVS):.3f}", f"{mean_ar(r, BD):.3f}"]
                + [f"{r[sc]['timeout']:.2f}" for sc in ("corridor",)]
            )
    head = (
        ["arm", "seed"]
        + [f"{sc} ({e})" for sc, e in ENVS.items()]
        + ["b-e mean", "b-d mean", "corridor timeout"]
    )
    print(markdown(head, rows))
    base, trial = arms["shipped recipe"], arms["crowd_doors"]
    be_base = statistics.mean(mean_ar(r, ENVS) for r in base)
    bd_base = statistics.mean(mean_ar(r, BD) for r in base)
    print(f"\nbaseline ({len(base)} seeds): b-e {be_base:.3f}, b-d {bd_base:.3f}")
    if not trial:
        return
    be = [mean_ar(r, ENVS) for r in trial]
    bd = [mean_ar(r, BD) for r in trial]
    print(f"crowd_doors ({len(trial)} seeds): b-e {statistics.mean(be):.3f}, b-d {statistics.mean(bd):.3f}")
    if be[0] < min(mean_ar(r, ENVS) for r in base):
        print("rule: seed 0 is below every baseline seed on b-e -> stop, not adopted")
    elif len(trial) == 2 and 3 * (be_base + 0.05) - sum(be) > 0.959:
        print(
            f"rule: seed 2 would need b-e {3 * (be_base + 0.05) - sum(be):.3f} > 0.959 -> stop, not adopted"
        )
    elif len(trial) == 3:
        ok = statistics.mean(be) >= be_base + 0.05 and statistics.mean(bd) >= bd_base - 0.02
        print(
            f"rule: b-e >= {be_base + 0.05:.3f} and b-d >= {bd_base - 0.02:.3f} -> {'ADOPT' if ok else 'not adopted'}"
        )


if __name__ == "__main__":
    main()
