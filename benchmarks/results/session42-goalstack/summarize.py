"""Session 42's trial: the Comb1 log map with the goal stacked over the 3 frames, paired with the AMD
draws of the shipped config.

    python benchmarks/results/session42-goalstack/summarize.py > benchmarks/results/session42-goalstack/summary.md

Reads the committed run folders only (`../paired_trial.py` says which): this folder's `goalstack_s<S>/` and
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
        "Session 42: the Comb1 log map with a stacked goal",
        "goalstack_s*",
        "goal_frames: 3 (this trial)",
    )
