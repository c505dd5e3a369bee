"""Every tested checkpoint of a run on some scenarios: a table and a plot of Ar against the epoch.

A run keeps each tested epoch's policy in `RUN/tested/epoch_NNNN.pt` (with its in-training test reach on
the config's `eval_scenarios`). This script evaluates each of them on `--scenario` (seeds 0 .. episodes-1,
as `lognav eval`), caches one JSON per checkpoint under `--out` (`lognav eval --json`'s layout, so a rerun
only evaluates what is missing), then prints a Markdown table (epoch, test reach, Ar and timeout per
scenario) and writes `OUT/sweep.csv` and `OUT/sweep.png`. It answers "when in training does a skill appear
or go?" (docs/decisions.md, session 10: the corridor is lost while the crowd and circle are learnt).

Usage: python benchmarks/checkpoint_sweep.py RUN --scenario narrow corridor --episodes 20 --out DIR
       python benchmarks/checkpoint_sweep.py --compare DIR1 DIR2 ... --column corridor_Ar --out FIG.png
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import numpy as np

from lognav.eval.report import fmt, markdown, write_csv


def read_test_log(run: Path) -> dict[int, tuple[float, float]]:
    """`{epoch: (ReachRate, wall_time min)}` of the run's in-training tests (`RUN/log.csv`; the wall time
    is the training time so far, warm start included, summed over resumes)."""
    with open(run / "log.csv", newline="") as f:
        return {
            int(r["epoch"]): (float(r["ReachRate"]), float(r["wall_time"]) / 60.0)
            for r in csv.DictReader(f)
            if r["ReachRate"] not in ("", "nan")
        }


def sweep(
    run: Path, scenarios: list[str], episodes: int, out: Path, threads: int = 1, sampled: bool = False
) -> list[dict]:
    """One row per tested checkpoint: `{"epoch", "wall_min", "test_reach", "<scenario>_Ar", "<scenario>_timeout"}`.

    `sampled` draws the actions from the policy's Gaussian (`lognav eval --sampled`, Table II's protocol);
    its cache files end in `.sampled.json`, so the two protocols never mix."""
    from tqdm import tqdm

    from lognav.eval.metrics import jsonable
    from lognav.eval.report import run_eval

    ckpts = sorted((run / "tested").glob("epoch_*.pt"))
    if not ckpts:
        raise SystemExit(f"{run}/tested: no epoch_*.pt (runs before session 9 keep no tested checkpoints)")
    out.mkdir(parents=True, exist_ok=True)
    tests, rows = read_test_log(run), []
    for c in tqdm(ckpts, desc=run.name, unit="ckpt"):
        cache = out / f"{c.stem}{'.sampled' if sampled else ''}.json"
        m = json.loads(cache.read_text()) if cache.is_file() else {}
        if not all(s in m for s in scenarios):
            m = jsonable(
                run_eval(
                    str(c),
                    scenarios,
                    episodes,
                    0,
                    None,
                    progress=False,
                    torch_threads=threads,
                    deterministic=not sampled,
                )["metrics"]
            )
            tmp = cache.with_suffix(".tmp")
            tmp.write_text(json.dumps(m))
            tmp.replace(cache)
        epoch = int(c.stem.split("_")[1])
        reach, wall = tests.get(epoch, (float("nan"), float("nan")))
        row = {"epoch": epoch, "wall_min": wall, "test_reach": reach}
        for s in scenarios:
            row[f"{s}_Ar"], row[f"{s}_timeout"] = m[s]["Ar"], m[s]["timeout"]
        rows.append(row)
    return rows


def _figure():
    """`(plt, fig, ax)`: one 7 x 3.6 in axes, headless."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.6))
    return plt, fig, ax


def _save(plt, fig, ax, ylabel: str, title: str, path: Path) -> None:
    """Rates against the epoch: labels, grid, legend, PNG at `path`."""
    ax.set(xlabel="epoch", ylabel=ylabel, ylim=(-0.02, 1.02), title=title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot(rows: list[dict], scenarios: list[str], title: str, path: Path) -> None:
    """Test reach and each scenario's Ar (solid) and timeout (dotted) against the epoch."""
    plt, fig, ax = _figure()
    e = [r["epoch"] for r in rows]
    ax.plot(e, [r["test_reach"] for r in rows], "k-o", ms=3, label="in-training test reach")
    for s, color in zip(scenarios, plt.rcParams["axes.prop_cycle"].by_key()["color"], strict=False):
        ax.plot(e, [r[f"{s}_Ar"] for r in rows], "-o", ms=3, color=color, label=f"{s} Ar")
        ax.plot(e, [r[f"{s}_timeout"] for r in rows], ":", color=color, label=f"{s} timeout")
    _save(plt, fig, ax, "rate", title, path)


def compare(dirs: list[Path], column: str, path: Path) -> None:
    """One column (e.g. `corridor_Ar`) of several sweeps' `sweep.csv` against the epoch, one line per sweep."""
    plt, fig, ax = _figure()
    for d in dirs:
        with open(d / "sweep.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        ax.plot([int(r["epoch"]) for r in rows], [float(r[column]) for r in rows], "-o", ms=3, label=d.name)
    _save(plt, fig, ax, column, f"{column} of tested checkpoints", path)
    print(f"wrote {path}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", type=Path, nargs="?", help="a training run directory with tested/epoch_*.pt")
    p.add_argument("--scenario", nargs="+")
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--out", type=Path, required=True, help="folder for the per-checkpoint JSON, CSV and PNG")
    p.add_argument("--threads", type=int, default=1, help="torch threads (1 is fastest on shared cores)")
    p.add_argument("--sampled", action="store_true", help="sample the actions (Table II's protocol)")
    p.add_argument("--compare", type=Path, nargs="+", help="instead: plot --column of these sweep folders")
    p.add_argument("--column", default="corridor_Ar", help="with --compare: the sweep.csv column to plot")
    a = p.parse_args()
    if a.compare:
        compare(a.compare, a.column, a.out)
        return
    if a.run is None or not a.scenario:
        p.error("a run and --scenario are needed (or --compare)")
    rows = sweep(a.run, a.scenario, a.episodes, a.out, a.threads, a.sampled)
    keys = list(rows[0])
    print(markdown(keys, [[fmt(r[k]) for k in keys] for r in rows]))
    for s in a.scenario:
        x, y = np.array([r["test_reach"] for r in rows]), np.array([r[f"{s}_Ar"] for r in rows])
        ok = np.isfinite(x)
        if ok.sum() > 2 and y[ok].std() > 0:
            print(f"corr(test reach, {s} Ar) = {np.corrcoef(x[ok], y[ok])[0, 1]:.2f}")
    write_csv(a.out / "sweep.csv", rows)
    plot(
        rows,
        a.scenario,
        f"{a.run.name}: tested checkpoints ({a.episodes} episodes each)",
        a.out / "sweep.png",
    )
    print(f"wrote {a.out / 'sweep.csv'} and {a.out / 'sweep.png'}")


if __name__ == "__main__":
    main()
