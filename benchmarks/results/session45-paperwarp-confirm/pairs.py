"""Figure: `logmappaper` against the shipped warp, seed by seed, on the AMD EPYC (Table II's protocol).

    cd benchmarks/results/session45-paperwarp-confirm && python pairs.py   # writes pairs.png beside this file

Left: b-e (mean Ar over circle1 / circle2 / cross / corridor), one line per seed from the shipped config's
draw to `logmappaper`'s. Right: the corridor alone, the dashed line the rules' pass (Ar >= 0.2). Seeds 0-4
and 7: session 44's rule (session 44-45); seeds 5 and 6: this folder's rule (hollow markers).
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import matplotlib.pyplot as plt  # noqa: E402
from paired_trial import slope_panel  # noqa: E402
from summarize import AMD_SHIPPED, CORRIDOR_PASS, FRESH_SHIPPED, HERE, S44, draw, evaluated  # noqa: E402


def main() -> None:
    shipped = {d["seed"]: d for d in (draw(r) for r in AMD_SHIPPED + FRESH_SHIPPED)}
    trial = sorted(evaluated(S44, "paper_s*") + evaluated(HERE, "paper_s*"), key=lambda d: d["seed"])
    fresh = {d["seed"] for d in evaluated(HERE, "paper_s*")}
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for ax, key, title in ((axes[0], "be", "b-e (Ar, 4 scenarios)"), (axes[1], "corridor", "corridor Ar")):
        value = (lambda d: d["be"]) if key == "be" else (lambda d: d["ar"][3])
        pairs = [(t["seed"], value(shipped[t["seed"]]), value(t)) for t in trial]
        slope_panel(ax, pairs, fresh, title, ("shipped warp", "logmappaper"))
    axes[1].axhline(CORRIDOR_PASS, ls="--", color="k", lw=0.8)
    fig.suptitle("Comb1 log map, AMD EPYC, 50 sampled episodes per scenario (hollow: fresh seeds 5, 6)")
    fig.tight_layout()
    fig.savefig(HERE / "pairs.png", dpi=110)


if __name__ == "__main__":
    main()
