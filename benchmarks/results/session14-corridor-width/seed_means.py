"""Env. e's Ar against the corridor's width over three training seeds per Comb1 method.

Seed 0 (the shipped models) comes from this folder's `<method>-comb1_w<W>.json` (`corridor_width.py` on
the models in models/), seeds 1 and 2 from `seeds/<method>-comb1-s<i>_w<W>.json` (the same script on the
best.pt of the seed runs listed in README.md; widths 1.4 and 1.6 m only); at 1.2 m, Env. e itself, seeds 1
and 2 are the corridor column of their committed `eval_50ep.json` (the same 50 episodes).

Usage: python seed_means.py   (prints a Markdown table: per method and width, mean and the three draws)
"""

import json
import statistics
from pathlib import Path

from lognav.eval.report import markdown

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
EVAL_1_2 = {  # seeds 1 and 2 at 1.2 m: the runs' committed evaluations on Env. b-e
    "logmap": [RESULTS / f"session11-trials/lrstep60-s{i}" for i in (1, 2)],
    "gridmap": [RESULTS / f"session12-retrain/gridmap-step-s{i}" for i in (1, 2)],
    "sensor": [RESULTS / f"session13-seeds/sensor-s{i}" for i in (1, 2)],
    "angular": [RESULTS / f"session13-seeds/angular-s{i}" for i in (1, 2)],
}
WIDTHS = (1.2, 1.4, 1.6)


def draws(method: str, width: float) -> list[float]:
    """Ar of seeds 0, 1, 2 of `method`'s Comb1 recipe on the corridor `width` m wide."""
    out = [json.loads((HERE / f"{method}-comb1_w{width:.1f}.json").read_text())["Ar"]]
    for i, d in zip((1, 2), EVAL_1_2[method], strict=True):
        if width == 1.2:
            out.append(json.loads((d / "eval_50ep.json").read_text())["corridor"]["Ar"])
        else:
            out.append(json.loads((HERE / f"seeds/{method}-comb1-s{i}_w{width:.1f}.json").read_text())["Ar"])
    return out


def main() -> None:
    rows = []
    for m in EVAL_1_2:
        cells = []
        for w in WIDTHS:
            a = draws(m, w)
            cells.append(f"{statistics.mean(a):.3f} ({' / '.join(f'{x:.3f}' for x in a)})")
        rows.append([m, *cells])
    print(markdown(["method"] + [f"{w:.1f} m: mean (s0 / s1 / s2)" for w in WIDTHS], rows))


if __name__ == "__main__":
    main()
