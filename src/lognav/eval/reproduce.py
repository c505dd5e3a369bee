"""`lognav reproduce`: the paper's Table II from the shipped models, beside the paper's numbers.

Comb2 models (`models/<method>-comb2.pt`) are tested on Env. a (env_a_crowd and env_a_narrow, each
reported and then pooled as "Env. a"), Comb1 models (`models/<method>-comb1.pt`) on Env. b-e (circle1,
circle2, cross, corridor), every one on the same seeded episodes, and ORCA (privileged) on all of them.
A model file that is absent or cannot be loaded gives a row marked `missing` / `unloadable` (the paper's
numbers stay beside it), so the command runs with whatever is there. It also writes the trajectory
figures (first episode of each scenario, one panel per method, like Figs. 6-8) and the training curves
from each model's CSV log (`models/<method>-<combo>.csv`: epoch, EpRet, ReachRate; like Fig. 4).
"""

from __future__ import annotations

import csv
import math
import time
from pathlib import Path

from lognav.eval.metrics import aggregate
from lognav.eval.paper import ENVS, METHOD_LABELS, METHODS, paper_numbers
from lognav.eval.report import PRIVILEGED_NOTE, ar_cell, fmt, markdown, write_csv, write_json

COMBOS = ("comb1", "comb2")
TABLE_HEADERS = [
    "Env.",
    "scenario",
    "method",
    "Ar (± 95 % over episodes)",
    "Aav",
    "Aav arrived",
    "Atd",
    "paper Ar",
    "paper Aav",
    "paper Atd",
    "coll. static / robot",
    "timeout",
    "robot-episodes",
    "note",
]


def model_path(models_dir: str | Path, method: str, combo: str) -> Path:
    return Path(models_dir) / f"{method}-{combo}.pt"


def find_models(
    models_dir: str | Path, torch_threads: int | None = 1, deterministic: bool = True, guard: bool = False
) -> dict[tuple[str, str], dict]:
    """`(method, combo) -> {"path", "controller" | None, "status"}` for every expected model file.

    status: `ok`, `missing` (no file) or `unloadable: <reason>` (the loader's error message).
    """
    from lognav.eval.controllers import make_controller

    found = {}
    for combo in COMBOS:
        for method in METHODS:
            p = model_path(models_dir, method, combo)
            entry = {"path": str(p), "controller": None, "status": "missing"}
            if p.is_file():
                try:
                    entry["controller"] = make_controller(
                        str(p), deterministic=deterministic, torch_threads=torch_threads, guard=guard
                    )
                    entry["status"] = "ok"
                except (ValueError, NotImplementedError, OSError, RuntimeError) as e:
                    entry["status"] = f"unloadable: {e}"
            found[(method, combo)] = entry
    return found


def read_training_log(path: str | Path) -> dict[str, list[float]] | None:
    """Columns of a training CSV as float lists (unparsable cells skipped per column); None if no file."""
    path = Path(path)
    if not path.is_file():
        return None
    cols: dict[str, list[float]] = {}
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                if k is None:
                    continue
                try:
                    cols.setdefault(k, []).append(float(v))
                except (TypeError, ValueError):
                    cols.setdefault(k, []).append(float("nan"))
    return cols


CURVE_LABELS = {"EpRet": "EpRet (episode return)", "ReachRate": "in-training test reach rate"}
"""The y labels of Fig. 4's two panels, by log column."""


def curve_points(cols: dict[str, list[float]], key: str) -> tuple[list[float], list[float]]:
    """(epochs, values) of log column `key` where it is finite. ReachRate is written on test epochs only
    (nan elsewhere), and a line through nans draws nothing, so the curve joins the test epochs."""
    if "epoch" not in cols or key not in cols:
        return [], []
    pairs = [(e, v) for e, v in zip(cols["epoch"], cols[key], strict=True) if math.isfinite(v)]
    return [e for e, _ in pairs], [v for _, v in pairs]


def plot_training_curves(
    models_dir: str | Path, combo: str, path: str | Path
) -> tuple[Path | None, list[str]]:
    """Fig. 4: EpRet and ReachRate per epoch of every `<method>-<combo>.csv` in models_dir, one line each.

    Returns (the PNG path or None when no log has the columns, the methods plotted).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    logs = {}
    for method in METHODS:
        cols = read_training_log(Path(models_dir) / f"{method}-{combo}.csv")
        if cols and "epoch" in cols and ("EpRet" in cols or "ReachRate" in cols):
            logs[method] = cols
    if not logs:
        return None, []
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), dpi=90)
    for method, cols in logs.items():
        for ax, key in zip(axes, CURVE_LABELS, strict=True):
            x, y = curve_points(cols, key)
            if x:
                marker = "o" if key == "ReachRate" else None
                ax.plot(x, y, lw=1.2, marker=marker, ms=3, label=METHOD_LABELS[method])
    for ax, label in zip(axes, CURVE_LABELS.values(), strict=True):
        ax.set_xlabel("epoch")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Training on {combo.capitalize()}", fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path, list(logs)


def _table_row(env, scenario, method_label, m, paper, note) -> dict:
    row = {"env": env, "scenario": scenario, "method": method_label, "note": note}
    for k in ("Ar", "Aav", "Atd"):
        row[k] = None if m is None else m[k]
        row[f"paper_{k}"] = None if paper is None else paper[k]
    row["Ar_se"] = None if m is None else m["Ar_se"]
    row["Aav_arrived"] = None if m is None else m["Aav_arrived"]
    for k in ("collision_static", "collision_robot", "collision_pedestrian", "timeout", "time_to_goal"):
        row[k] = None if m is None else m[k]
    for k in ("n_episodes", "n_robot_episodes", "n_robot_steps", "n_arrived"):
        row[k] = None if m is None else m[k]
    return row


def table_cells(r: dict) -> list[str]:
    """One Table II row (a `rows` entry of table2.json) as Markdown cells, in `TABLE_HEADERS` order."""
    coll = (
        "-"
        if r["collision_static"] is None
        else f"{fmt(r['collision_static'])} / {fmt(r['collision_robot'])}"
    )
    return [
        r["env"],
        r["scenario"],
        r["method"],
        ar_cell(r["Ar"], r.get("Ar_se")),
        fmt(r["Aav"]),
        fmt(r.get("Aav_arrived")),
        fmt(r["Atd"]),
        fmt(r["paper_Ar"]),
        fmt(r["paper_Aav"], 4 if r["paper_Aav"] == 0.5304 else 3),
        fmt(r["paper_Atd"]),
        coll,
        fmt(r["timeout"]),
        "-" if r["n_robot_episodes"] is None else str(r["n_robot_episodes"]),
        r["note"],
    ]


# expected cost of a scenario's episodes relative to each other (robots x steps): big jobs start first
_COST = {"circle2": 6, "circle1": 3, "corridor": 2, "env_a_narrow": 2, "env_a_crowd": 2, "cross": 1}
_WORKER_CONTROLLERS: dict = {}


def _eval_job(
    spec: str,
    scenario: str,
    episodes: int,
    seed: int,
    torch_threads: int | None,
    deterministic: bool,
    guard: bool = False,
):
    """One (controller, scenario) evaluation in a worker process; controllers are loaded once per process."""
    from lognav.eval.controllers import make_controller
    from lognav.eval.runner import evaluate

    key = (spec, deterministic, guard)
    if key not in _WORKER_CONTROLLERS:
        _WORKER_CONTROLLERS[key] = make_controller(
            spec,
            deterministic=deterministic,
            torch_threads=torch_threads or 1,
            guard=guard and spec != "orca",
        )
    return evaluate(_WORKER_CONTROLLERS[key], scenario, episodes, seed, progress=False)


def _run_jobs(
    jobs, controllers, episodes, seed, workers, torch_threads, bar, deterministic=True, guard=False
) -> dict:
    """`{(method, scenario): ScenarioResult}` for `jobs` = [(method, controller spec, scenario)]."""
    from lognav.eval.runner import evaluate

    results = {}
    if workers <= 1:
        for method, spec, sc in jobs:
            bar.set_postfix_str(f"{method} {sc}")
            results[(method, sc)] = evaluate(controllers[spec], sc, episodes, seed, progress=False, bar=bar)
        return results
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    order = sorted(jobs, key=lambda j: -_COST.get(j[2], 1))
    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn")) as pool:
        futures = {
            pool.submit(_eval_job, spec, sc, episodes, seed, torch_threads, deterministic, guard): (m, sc)
            for m, spec, sc in order
        }
        for fut in as_completed(futures):
            results[futures[fut]] = fut.result()
            bar.update(episodes)
            bar.set_postfix_str(" ".join(futures[fut]))
    return results


def reproduce(
    episodes: int = 50,
    out: str | Path = "reproduce",
    models_dir: str | Path = "models",
    seed: int = 0,
    orca: bool = True,
    progress: bool = True,
    torch_threads: int | None = 1,
    workers: int = 1,
    deterministic: bool = True,
    guard: bool = False,
) -> dict:
    """Build Table II; write `table2.md/.csv/.json`, trajectory and curve figures in `out`.

    `deterministic=False` samples the learned policies' actions from their Gaussians (seeded per
    episode, `LearnedController`); ORCA is the same either way. `guard=True` puts the safety guard
    (`lognav.sim.guard`, not the paper's method) behind every learned policy; ORCA runs without it.

    `workers` > 1 runs the (method, scenario) evaluations in that many processes (one torch thread
    each); every evaluation is seeded the same way, so the table does not depend on `workers`.

    Returns `{"rows", "missing", "files", "markdown", "wall_s"}`.
    """
    from tqdm import tqdm

    from lognav.eval.render import save_trajectory_panels

    t0 = time.perf_counter()
    out = Path(out)
    models = find_models(models_dir, torch_threads, deterministic, guard)
    missing = [f"{e['path']} ({e['status']})" for e in models.values() if e["status"] != "ok"]
    orca_ctrl = None
    if orca:
        from lognav.baselines import OrcaController

        orca_ctrl = OrcaController()

    # what runs where: (env, method key, label, controller)
    plan = []
    for env, spec in ENVS.items():
        for method in METHODS:
            label = METHOD_LABELS[method] + (" + guard" if guard else "")
            plan.append((env, method, label, models[(method, spec["combo"])]))
        if orca_ctrl is not None:
            plan.append(
                (env, "orca", "ORCA (privileged)", {"controller": orca_ctrl, "status": "ok", "path": ""})
            )
    n_eps = sum(episodes * len(ENVS[env]["scenarios"]) for env, _, _, e in plan if e["status"] == "ok")

    jobs = [
        (method, "orca" if method == "orca" else entry["path"], sc)
        for env, method, _, entry in plan
        if entry["status"] == "ok"
        for sc in ENVS[env]["scenarios"]
    ]
    controllers = {"orca": orca_ctrl} | {
        e["path"]: e["controller"] for e in models.values() if e["status"] == "ok"
    }
    with tqdm(total=n_eps, desc="reproduce Table II", unit="ep", disable=not progress) as bar:
        results = _run_jobs(
            jobs, controllers, episodes, seed, workers, torch_threads, bar, deterministic, guard
        )

    rows, panels = [], {}
    for env, method, label, entry in plan:
        scenarios = ENVS[env]["scenarios"]
        paper = paper_numbers(env, method)
        env_name = f"Env. {env}"
        if entry["status"] != "ok":
            note = f"{entry['status']}: {entry['path']}"
            rows.append(_table_row(env_name, "+".join(scenarios), label, None, paper, note))
            continue
        recs = []
        note = "privileged" if method == "orca" else ""
        for sc in scenarios:
            res = results[(method, sc)]
            recs += res.records
            panels.setdefault(sc, []).append((res.snapshot, res.trails, label))
            if len(scenarios) > 1:
                rows.append(_table_row(env_name, sc, label, res.metrics, None, note))
        rows.append(_table_row(env_name, "+".join(scenarios), label, aggregate(recs), paper, note))

    files = []
    for sc, pans in panels.items():
        p = save_trajectory_panels(pans, out / f"{sc}_trajectories.png", f"{sc}, seed {seed} (first episode)")
        files.append(str(p))
    curves_notes = []
    for combo in COMBOS:
        p, plotted = plot_training_curves(models_dir, combo, out / f"curves_{combo}.png")
        if p is None:
            curves_notes.append(f"no training logs for {combo} ({Path(models_dir)}/<method>-{combo}.csv)")
        else:
            files.append(str(p))
            absent = [m for m in METHODS if m not in plotted]
            if absent:
                curves_notes.append(f"{combo}: no training log for {', '.join(absent)}")

    wall = time.perf_counter() - t0
    md = [
        f"# Table II reproduction: {episodes} episodes per scenario (seeds {seed}..{seed + episodes - 1}); "
        f"the paper used 50"
        + ("; learned policies' actions sampled from their Gaussians" if not deterministic else "")
        + ("; every learned policy behind the safety guard (lognav.sim.guard)" if guard else ""),
        "",
        "Comb2 models on Env. a (env_a_crowd, env_a_narrow, pooled), Comb1 models on Env. b-e. "
        "Ar over robot-episodes, with the half-width of its 95 % interval over episodes (1.96 standard errors, "
        "episodes as the unit: the evaluation's noise, not the spread between training seeds); "
        "Aav (rad/s) over robot-steps of robots still going, Aav arrived over the robot-steps of the robots "
        "that arrived (robots standing until the time limit lower Aav, not Aav arrived; the paper gives "
        "Aav only); Atd (m) over arrived robots. "
        "The paper's numbers are for Env. a pooled.",
        "",
        markdown(TABLE_HEADERS, [table_cells(r) for r in rows]),
        "",
    ]
    if orca_ctrl is not None:
        md += [PRIVILEGED_NOTE, ""]
    if missing:
        md += ["**Missing models** (their rows say so): " + "; ".join(missing), ""]
    if curves_notes:
        md += ["Training curves: " + "; ".join(curves_notes), ""]
    md.append(f"Wall time {wall:.1f} s.")
    text = "\n".join(md)
    out.mkdir(parents=True, exist_ok=True)
    (out / "table2.md").write_text(text + "\n")
    files += [str(out / "table2.md"), str(write_csv(out / "table2.csv", rows))]
    files.append(
        str(
            write_json(
                out / "table2.json",
                {
                    "episodes": episodes,
                    "seed": seed,
                    "actions": "mean" if deterministic else "sampled",
                    "guard": guard,
                    "rows": rows,
                    "missing": missing,
                    "wall_s": wall,
                },
            )
        )
    )
    return {"rows": rows, "missing": missing, "files": files, "markdown": text, "wall_s": wall}
