"""Figure: `logmappaper` against the shipped warp on Comb2, seed by seed, on the AMD EPYC (Table II's Env. a).

    python benchmarks/results/session46-comb2-paper/pairs.py   # writes pairs.png beside this file

Panels: Env. a (env_a_crowd + env_a_narrow pooled), env_a_crowd, env_a_narrow; one line per seed from the
shipped config's draw to `logmappaper`'s. Seed 0: session 45's probe (filled); seeds 1-4: this folder's rule
(hollow markers). The dashed line: the paper's log map on Env. a (0.905).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import matplotlib.pyplot as plt  # noqa: E402
from paired_trial import slope_panel  # noqa: E402
from summarize import FRESH, HERE, PAPER_A, runs  # noqa: E402


def main() -> None:
    trial, shipped = runs()
    seeds = [s for s in sorted(trial) if s in shipped]
    fig, axes = plt.subplots(1, 3, figsize=(11, 4))
    panels = (("a", "Env. a (pooled)"), ("crowd", "env_a_crowd"), ("narrow", "env_a_narrow"))
    for ax, (key, title) in zip(axes, panels, strict=True):
        pairs = [(s, shipped[s][key], trial[s][key]) for s in seeds]
        slope_panel(ax, pairs, set(FRESH), title, ("shipped warp", "logmappaper"))
    axes[0].axhline(PAPER_A, ls="--", color="k", lw=0.8)  # the paper's log map on Env. a (Table II)
    axes[0].annotate(f"paper {PAPER_A:.3f}", (-0.25, PAPER_A), fontsize=7, va="bottom")
    axes[0].set_ylabel("Ar (50 sampled episodes per scenario)")
    fig.suptitle(
        "Comb2 log map, AMD EPYC (hollow: fresh seeds, this session's rule; filled: seed 0, the probe)"
    )
    fig.tight_layout()
    fig.savefig(HERE / "pairs.png", dpi=110)


if __name__ == "__main__":
    main()
