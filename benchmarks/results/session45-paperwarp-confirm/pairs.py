"""Figure: `logmappaper` against the shipped warp, seed by seed, on the AMD EPYC (Table II's protocol).

    cd benchmarks/results/session45-paperwarp-confirm && python pairs.py   # writes pairs.png beside this file

Left: b-e (mean Ar over circle1 / circle2 / cross / corridor), one line per seed from the shipped config's
draw to `logmappaper`'s. Right: the corridor alone, the dashed line the rules' pass (Ar >= 0.2). Seeds 0-4
and 7: session 44's rule (session 44-45); seeds 5 and 6: this folder's rule (hollow markers).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from summarize import AMD_SHIPPED, CORRIDOR_PASS, FRESH_SHIPPED, HERE, S44, draw, evaluated  # noqa: E402


def main() -> None:
    shipped = {d["seed"]: d for d in (draw(r) for r in AMD_SHIPPED + FRESH_SHIPPED)}
    trial = sorted(evaluated(S44, "paper_s*") + evaluated(HERE, "paper_s*"), key=lambda d: d["seed"])
    fresh = {d["seed"] for d in evaluated(HERE, "paper_s*")}
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for ax, key, title in ((axes[0], "be", "b-e (Ar, 4 scenarios)"), (axes[1], "corridor", "corridor Ar")):
        for t in trial:
            s = shipped[t["seed"]]
            pair = [s[key], t[key]] if key == "be" else [s["ar"][3], t["ar"][3]]
            colour = "tab:green" if pair[1] > pair[0] else "tab:red"
            ax.plot([0, 1], pair, color=colour, alpha=0.6)
            face = "none" if t["seed"] in fresh else colour
            ax.scatter([1], [pair[1]], facecolors=face, edgecolors=colour, zorder=3)
            ax.scatter([0], [pair[0]], color="grey", zorder=3)
            ax.annotate(f"s{t['seed']}", (1.03, pair[1]), fontsize=7, va="center")
        ax.set_xticks([0, 1], ["shipped warp", "logmappaper"])
        ax.set_xlim(-0.3, 1.3)
        ax.set_title(title)
    axes[1].axhline(CORRIDOR_PASS, ls="--", color="k", lw=0.8)
    fig.suptitle("Comb1 log map, AMD EPYC, 50 sampled episodes per scenario (hollow: fresh seeds 5, 6)")
    fig.tight_layout()
    fig.savefig(HERE / "pairs.png", dpi=110)


if __name__ == "__main__":
    main()
