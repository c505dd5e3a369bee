"""Figure: every committed draw of the Comb1 log-map recipe, by CPU type and setting, on b-d and the corridor.

    python benchmarks/results/session34-wide-confirm/cpu_draws.py   # writes cpu_draws.png beside this file

One dot per seed (Table II's protocol: 50 episodes, sampled actions). Groups: the shipped config on the Intel
Xeon (seeds 0-5, sessions 22-23), on the AMD EPYC with default kernels (seeds 0-7, sessions 31, 33, 34), on
the AMD EPYC with oneDNN capped at AVX512_CORE (seeds 0-3, session 32), and (16, 32, 64) on the AMD EPYC
(seeds 0-7, sessions 33-34). The dashed line is the corridor "pass" of the rules (Ar >= 0.2).
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from summarize import CORRIDOR_PASS, HERE, session33, ship_run, wide_run  # noqa: E402


def groups(s33, s30) -> list[tuple[str, list[Path]]]:
    """(label, run folders) for each group of draws, in the figure's order."""
    isa = HERE.parent / "session32-isa"
    return [
        ("Intel Xeon\nshipped", [s30.shipped_run(s) for s in range(6)]),
        ("AMD EPYC\nshipped", [ship_run(s, s33) for s in range(8)]),
        ("AMD EPYC\noneDNN capped", [isa / f"isa_s{s}" for s in range(4)]),
        ("AMD EPYC\n(16, 32, 64)", [wide_run(s, s33) for s in range(8)]),
    ]


def main() -> None:
    s33 = session33()
    s30 = s33.session32().load("session30-batch", "s30")
    drawn = groups(s33, s30)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for i, (_, runs) in enumerate(drawn):
        scored = [s30.scores(json.loads((r / "eval_sampled_50ep.json").read_text())) for r in runs]
        bd = [b for _, b, _ in scored]
        corridor = [ar[3] for ar, _, _ in scored]
        xs = [i + (k - (len(runs) - 1) / 2) * 0.06 for k in range(len(runs))]
        for ax, ys in zip(axes, (bd, corridor), strict=True):
            ax.scatter(xs, ys, s=28, color=f"C{i}", zorder=3)
            ax.hlines(sum(ys) / len(ys), i - 0.3, i + 0.3, color=f"C{i}", lw=2)
            for x, y, r in zip(xs, ys, runs, strict=True):
                ax.annotate(r.name.rsplit("_s", 1)[-1], (x, y), fontsize=6, ha="center", va="bottom")
    axes[0].set(title="Env. b-d mean Ar (circle1, circle2, cross)", ylabel="Ar (50 episodes, sampled)")
    axes[1].set(title="Env. e (corridor) Ar")
    axes[1].axhline(CORRIDOR_PASS, ls="--", color="grey", lw=1)
    for ax in axes:
        ax.set_xticks(range(len(drawn)), [label for label, _ in drawn], fontsize=8)
        ax.set_ylim(-0.03, 1.0)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle("Comb1 log map: one dot per seed (label), bar = mean", fontsize=10)
    fig.tight_layout()
    out = HERE / "cpu_draws.png"
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
