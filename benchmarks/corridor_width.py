"""How Env. e's result depends on the corridor's width, which the paper does not give.

Our `corridor` (Env. e) is 1.2 m wide and 3 m long (src/lognav/scenarios/corridor.yaml; the paper says only
"a narrow corridor connecting two open regions"). This script writes the same scenario with the corridor
W m wide for each `--widths` (every wall end at y = +-0.6 moved to +-W/2; rooms, starts, goals and seeds
unchanged, so W = 1.2 is Env. e itself), evaluates each policy on each (seeds 0 .. episodes-1, as
`lognav eval`), caches one JSON per (policy, width) under `--out`, and writes `OUT/corridor_width.md`,
`.csv` and `.png` (Ar against the width, one line per policy).

Usage: python benchmarks/corridor_width.py [--policies models/logmap-comb1.pt ... orca]
       [--widths 1.2 1.4 1.6 2.0] [--episodes 50] --out DIR
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import yaml

from lognav.eval.report import markdown, run_eval, write_csv
from lognav.scenarios.schema import resolve_path

HALF_WIDTH = 0.6  # corridor.yaml: the corridor is |y| <= 0.6 m
DEFAULT_POLICIES = [f"models/{m}-comb1.pt" for m in ("logmap", "gridmap", "sensor", "angular")] + ["orca"]


def corridor_yaml(width: float) -> dict:
    """corridor.yaml as a dict with the corridor `width` m wide (walls at y = +-width / 2)."""
    sc = yaml.safe_load(resolve_path("corridor").read_text())

    def move(y: float) -> float:
        return round(width / 2, 6) * (1 if y > 0 else -1) if abs(abs(y) - HALF_WIDTH) < 1e-9 else y

    sc["walls"] = [[x0, move(y0), x1, move(y1)] for x0, y0, x1, y1 in sc["walls"]]
    sc["name"] = f"corridor_w{width:.1f}"
    sc["description"] = f"Env. e with a {width:.1f} m wide corridor (benchmarks/corridor_width.py)"
    return sc


def label(policy: str) -> str:
    """A policy's name in the table and its cache files: `models/x.pt` -> x, `runs/y/best.pt` -> y-best."""
    p = Path(policy)
    return f"{p.parent.name}-{p.stem}" if p.stem in ("best", "latest") else p.stem


def measure_variants(
    policies: list[str], variants: list[tuple[float, dict]], episodes: int, out: Path, tag: str
) -> list[dict]:
    """Evaluate each policy on each `(value, scenario dict)`; one row per pair, cached under `out`.

    The scenario is written to `OUT/<name>.yaml`, its result to `OUT/<policy label>_<tag.format(value)>.json`
    (`tag`: a format string such as `"w{:.1f}"`).
    Rows: `{"policy", "value", "Ar", "Ar_se", "timeout", "collision", "Atd"}`.
    """
    names = [label(p) for p in policies]
    if len(set(names)) < len(names):
        raise SystemExit(
            f"two policies would share a name (and a cache file): {names}; give them distinct names"
        )
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for value, sc in variants:
        path = out / f"{sc['name']}.yaml"
        path.write_text(yaml.safe_dump(sc, sort_keys=False, default_flow_style=None))
        for p in policies:
            cache = out / f"{label(p)}_{tag.format(value)}.json"
            if not cache.exists():
                m = run_eval(p, [str(path)], episodes, 0, None, progress=False)["metrics"][sc["name"]]
                tmp = cache.with_suffix(".tmp")
                tmp.write_text(json.dumps(m))
                tmp.replace(cache)
            m = json.loads(cache.read_text())
            rows.append(
                {
                    "policy": label(p),
                    "value": value,
                    **{k: m[k] for k in ("Ar", "Ar_se", "timeout", "collision", "Atd")},
                }
            )
    return rows


def measure(policies: list[str], widths: list[float], episodes: int, out: Path) -> list[dict]:
    """One row per (policy, width): `{"policy", "width", "Ar", "Ar_se", "timeout", "collision", "Atd"}`."""
    rows = measure_variants(policies, [(w, corridor_yaml(w)) for w in widths], episodes, out, "w{:.1f}")
    return [{"policy": r["policy"], "width": r.pop("value"), **r} for r in rows]


def plot(
    rows: list[dict],
    path: Path,
    key: str = "width",
    reference: float = 2 * HALF_WIDTH,
    xlabel: str = "corridor width (m); dotted: Env. e as in Table II",
    title: str = "Env. e: arrive rate against the corridor's width",
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for p in dict.fromkeys(r["policy"] for r in rows):
        rs = [r for r in rows if r["policy"] == p]
        ax.errorbar(
            [r[key] for r in rs],
            [r["Ar"] for r in rs],
            yerr=[1.96 * r["Ar_se"] for r in rs],
            marker="o",
            capsize=3,
            label=p,
        )
    ax.axvline(reference, color="grey", ls=":", lw=1)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("Ar (95 % interval over episodes)")
    ax.set_ylim(-0.02, 1.02)
    ax.legend(fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policies", nargs="+", default=DEFAULT_POLICIES)
    ap.add_argument("--widths", nargs="+", type=float, default=[1.2, 1.4, 1.6, 2.0])
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    rows = measure(args.policies, args.widths, args.episodes, args.out)
    widths = list(dict.fromkeys(r["width"] for r in rows))
    table = []
    for p in dict.fromkeys(r["policy"] for r in rows):
        by_w = {r["width"]: r for r in rows if r["policy"] == p}
        table.append([p] + [f"{by_w[w]['Ar']:.3f} ({by_w[w]['timeout']:.2f})" for w in widths])
    text = markdown(["policy"] + [f"{w:.1f} m" for w in widths], table)
    text += f"\n\nAr (timeout fraction), {args.episodes} episodes per cell, seeds 0-{args.episodes - 1}.\n"
    print(text)
    (args.out / "corridor_width.md").write_text(text)
    write_csv(args.out / "corridor_width.csv", rows)
    plot(rows, args.out / "corridor_width.png")


if __name__ == "__main__":
    main()
