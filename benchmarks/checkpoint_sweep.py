"""Every tested checkpoint of a run on some scenarios: a table and a plot of Ar against the epoch.

A run keeps each tested epoch's policy in `RUN/tested/epoch_NNNN.pt` (with its in-training test reach on
the config's `eval_scenarios`). This script evaluates each of them on `--scenario` (seeds 0 .. episodes-1,
as `lognav eval`), caches one JSON per checkpoint under `--out` (`lognav eval --json`'s layout, so a rerun
only evaluates what is missing), then prints a Markdown table (epoch, test reach, Ar and timeout per
scenario) and writes `OUT/sweep.csv` and `OUT/sweep.png`. It answers "when in training does a skill appear
or go?" (docs/decisions.md, session 10: the corridor is lost while the crowd and circle are learnt).

With `--first-at X` it also answers "how long did training take to get there?" (DESIGN section 7's time
to train): the earliest checkpoint whose Ar on the first `--scenario` is >= X is evaluated again on fresh
episodes (seeds `--confirm-seed` onwards, which chose nothing), and the script prints that checkpoint's
training time and whether the fresh score holds X (session 48's rule). It picks nothing to ship.

Usage: python benchmarks/checkpoint_sweep.py RUN --scenario narrow corridor --episodes 20 --out DIR
       python benchmarks/checkpoint_sweep.py RUN --scenario circle2 --episodes 50 --out DIR --first-at 0.9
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

    ckpts = sorted((run / "tested").glob("epoch_*.pt"))
    if not ckpts:
        raise SystemExit(f"{run}/tested: no epoch_*.pt (runs before session 9 keep no tested checkpoints)")
    out.mkdir(parents=True, exist_ok=True)
    tests, rows = read_test_log(run), []
    for c in tqdm(ckpts, desc=run.name, unit="ckpt"):
        cache = out / f"{c.stem}{'.sampled' if sampled else ''}.json"
        m = evaluate_cached(c, scenarios, episodes, 0, cache, threads, sampled)
        epoch = int(c.stem.split("_")[1])
        reach, wall = tests.get(epoch, (float("nan"), float("nan")))
        row = {"epoch": epoch, "wall_min": wall, "test_reach": reach}
        for s in scenarios:
            row[f"{s}_Ar"], row[f"{s}_timeout"] = m[s]["Ar"], m[s]["timeout"]
        rows.append(row)
    return rows


def evaluate_cached(
    ckpt: Path, scenarios: list[str], episodes: int, seed: int, cache: Path, threads: int, sampled: bool
) -> dict:
    """`{scenario: metrics}` of one checkpoint (`lognav eval --json`'s layout), read from `cache` if it
    holds every scenario, else evaluated (episodes seeds `seed` .. `seed + episodes - 1`) and written there
    atomically."""
    from lognav.eval.metrics import jsonable
    from lognav.eval.report import run_eval

    m = json.loads(cache.read_text()) if cache.is_file() else {}
    if not all(s in m for s in scenarios):
        m = jsonable(
            run_eval(
                str(ckpt),
                scenarios,
                episodes,
                seed,
                None,
                progress=False,
                torch_threads=threads,
                deterministic=not sampled,
            )["metrics"]
        )
        tmp = cache.with_suffix(".tmp")
        tmp.write_text(json.dumps(m))
        tmp.replace(cache)
    return m


def first_reaching(rows: list[dict], scenario: str, threshold: float) -> dict | None:
    """The sweep row of the earliest epoch whose `<scenario>_Ar` is >= `threshold`, or None."""
    hits = [r for r in sorted(rows, key=lambda r: r["epoch"]) if r[f"{scenario}_Ar"] >= threshold]
    return hits[0] if hits else None


def time_to_reach(
    run: Path,
    rows: list[dict],
    scenario: str,
    threshold: float,
    episodes: int,
    confirm_seed: int,
    out: Path,
    threads: int = 1,
    sampled: bool = False,
) -> dict:
    """Time to train: the earliest checkpoint reaching `threshold` on `scenario` in the sweep, scored again
    on `episodes` fresh episodes from seed `confirm_seed`. Returns `{"epoch", "wall_min", "sweep_Ar",
    "fresh_Ar", "met"}` (epoch None and met False when no checkpoint reaches it); met needs both scores
    >= threshold."""
    row = first_reaching(rows, scenario, threshold)
    if row is None:
        return {"epoch": None, "wall_min": None, "sweep_Ar": None, "fresh_Ar": None, "met": False}
    name = f"epoch_{row['epoch']:04d}"
    cache = out / f"{name}.seed{confirm_seed}{'.sampled' if sampled else ''}.json"
    fresh = evaluate_cached(
        run / "tested" / f"{name}.pt", [scenario], episodes, confirm_seed, cache, threads, sampled
    )[scenario]["Ar"]
    return {
        "epoch": row["epoch"],
        "wall_min": row["wall_min"],
        "sweep_Ar": row[f"{scenario}_Ar"],
        "fresh_Ar": fresh,
        "met": bool(fresh >= threshold),
    }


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
    p.add_argument(
        "--first-at",
        type=float,
        metavar="X",
        help="time to train: the earliest checkpoint with Ar >= X on the first --scenario, re-scored",
    )
    p.add_argument(
        "--confirm-seed", type=int, default=1000, help="with --first-at: first seed of the fresh episodes"
    )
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
    if a.first_at is not None:
        s = a.scenario[0]
        t = time_to_reach(a.run, rows, s, a.first_at, a.episodes, a.confirm_seed, a.out, a.threads, a.sampled)
        if t["epoch"] is None:
            print(f"time to train: no tested checkpoint reaches {s} Ar >= {a.first_at}: not met")
        else:
            print(
                f"time to train: epoch {t['epoch']} after {t['wall_min']:.1f} min reaches {s} Ar {t['sweep_Ar']:.3f}"
                f" (seeds 0-{a.episodes - 1}); on seeds {a.confirm_seed}-{a.confirm_seed + a.episodes - 1}"
                f" {t['fresh_Ar']:.3f}: {'met' if t['met'] else 'not met'}"
            )


if __name__ == "__main__":
    main()
