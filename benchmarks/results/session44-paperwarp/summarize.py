"""Session 44's trial: the Comb1 log map warped as the paper group's code does (`logmappaper`), paired with
the AMD draws of the shipped config.

    python benchmarks/results/session44-paperwarp/summarize.py > benchmarks/results/session44-paperwarp/summary.md

Reads the committed run folders only (`../paired_trial.py` says which): this folder's `paper_s<S>/` and
`pairing_check/`, and the shipped config's AMD draws. The rule is `rules.md`.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from paired_trial import summarize  # noqa: E402

if __name__ == "__main__":
    summarize(
        HERE,
        "Session 44: the Comb1 log map warped as the paper group's code does",
        "paper_s*",
        "logmappaper (this trial)",
    )
