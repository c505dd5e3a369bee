"""Session 44's trial: the Comb1 log map warped as the paper group's code does (`logmappaper`), paired with
the AMD draws of the shipped config.

    python benchmarks/results/session44-paperwarp/summarize.py > benchmarks/results/session44-paperwarp/summary.md

Reads the committed run folders only (`../paired_trial.py` says which): this folder's `paper_s<S>/` and
`pairing_check/`, session 45's checks (`../session45-paperwarp-confirm/pairing_check/`, `paper_check/`: seeds 3,
4 and 7 ran in session 45) and the shipped config's AMD draws. The rule is `rules.md`.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from paired_trial import RESULTS, summarize  # noqa: E402

S45 = "../session45-paperwarp-confirm"

if __name__ == "__main__":
    summarize(
        HERE,
        "Session 44: the Comb1 log map warped as the paper group's code does",
        "paper_s*",
        "logmappaper (this trial)",
        checks=(
            (
                "Session 45's checks (seeds 3, 4 and 7)",
                f"{S45}/pairing_check",
                RESULTS / "session31-linear" / "ship_s0",
                "configs/logmap-comb1.yaml",
            ),
            ("", f"{S45}/paper_check", HERE / "paper_s0", "logmappaper-comb1.yaml"),
        ),
    )
