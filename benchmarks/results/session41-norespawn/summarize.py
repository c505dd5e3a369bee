"""Session 41's trial: the Comb1 log map without respawn, paired with the AMD draws of the shipped config.

    python benchmarks/results/session41-norespawn/summarize.py > benchmarks/results/session41-norespawn/summary.md

Reads the committed run folders only (`../paired_trial.py` says which): this folder's `norespawn_s<S>/` and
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
        HERE, "Session 41: the Comb1 log map without respawn", "norespawn_s*", "respawn: false (this trial)"
    )
