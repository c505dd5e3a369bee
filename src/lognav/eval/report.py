"""Reports of evaluation results: Markdown tables, CSV, JSON, and the `lognav eval` driver."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

from lognav.eval.metrics import METRIC_KEYS, jsonable

PRIVILEGED_NOTE = (
    "ORCA is privileged: it reads the true positions and velocities of all other robots and the exact "
    "obstacle polygons; the learned policies see only their own lidar."
)


def fmt(x, digits: int = 3) -> str:
    """A number for a table: `-` for None/NaN."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if isinstance(x, int):
        return str(x)
    return f"{x:.{digits}f}"


def ar_cell(ar, se) -> str:
    """`0.959 ± 0.016`: Ar and the half-width of its 95 % interval over episodes (1.96 Ar_se), or Ar alone."""
    if ar is None or se is None or not math.isfinite(se):
        return fmt(ar)
    return f"{fmt(ar)} ± {fmt(1.96 * se)}"


def markdown(headers: list[str], rows: list[list[str]]) -> str:
    """A GitHub Markdown table."""
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


EVAL_HEADERS = [
    "scenario",
    "Ar (± 95 %)",
    "Aav",
    "Aav arrived",
    "Atd",
    "coll. static",
    "coll. robot",
    "coll. ped.",
    "timeout",
    "time to goal (s)",
    "min sep. mean / min (m)",
    "min clear. mean / min (m)",
    "episodes",
    "robot-episodes",
    "arrived",
    "robot-steps",
]


def eval_row(name: str, m: dict) -> list[str]:
    return [
        name,
        ar_cell(m["Ar"], m.get("Ar_se")),
        fmt(m["Aav"]),
        fmt(m["Aav_arrived"]),
        fmt(m["Atd"]),
        fmt(m["collision_static"]),
        fmt(m["collision_robot"]),
        fmt(m["collision_pedestrian"]),
        fmt(m["timeout"]),
        fmt(m["time_to_goal"], 1),
        f"{fmt(m['min_separation_mean'], 2)} / {fmt(m['min_separation_min'], 2)}",
        f"{fmt(m['min_clearance_mean'], 2)} / {fmt(m['min_clearance_min'], 2)}",
        str(m["n_episodes"]),
        str(m["n_robot_episodes"]),
        str(m["n_arrived"]),
        str(m["n_robot_steps"]),
    ]


def eval_markdown(
    metrics: dict[str, dict],
    controller: str,
    episodes: int,
    seed: int,
    privileged: bool,
    sampled: bool = False,
    accel_limits: tuple[float, float] | None = None,
) -> str:
    """The `lognav eval` table: one row per scenario (`sampled`: the actions were drawn, not the mean;
    `accel_limits`: the worlds limited the robots' acceleration)."""
    head = (
        f"**{controller}**: {episodes} episodes per scenario, seeds {seed}..{seed + episodes - 1}"
        + (", actions sampled from the policy's Gaussian" if sampled else "")
        + (
            f", acceleration limited to {accel_limits[0]:g} m/s^2 and {accel_limits[1]:g} rad/s^2"
            if accel_limits is not None
            else ""
        )
        + ". "
        "Ar, collision and timeout rates over robot-episodes (Ar ± the half-width of its 95 % interval, "
        "episodes as the unit); Aav (rad/s) over robot-steps, Aav arrived over those of the arrived robots; "
        "Atd (m) and "
        "time to goal over arrived robots."
    )
    table = markdown(EVAL_HEADERS, [eval_row(s, m) for s, m in metrics.items()])
    return head + "\n\n" + table + ("\n\n" + PRIVILEGED_NOTE if privileged else "")


def write_csv(path: str | Path, rows: list[dict]) -> Path:
    """Rows of dicts as CSV (columns: union of keys in first-seen order; None/NaN as empty)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    cols: list[str] = []
    for r in rows:
        cols += [k for k in r if k not in cols]
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in jsonable(r).items()})
    return path


def write_json(path: str | Path, obj) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(jsonable(obj), indent=2) + "\n")
    return path


def run_eval(
    spec: str,
    scenarios: list[str],
    episodes: int = 50,
    seed: int = 0,
    out: str | Path | None = None,
    progress: bool = True,
    torch_threads: int | None = 1,
    deterministic: bool = True,
    guard: bool = False,
    accel_limits: tuple[float, float] | None = None,
) -> dict:
    """Evaluate the controller `spec` (`make_controller`) on each scenario; write files in `out` if given.

    `deterministic=False` samples a learned policy's actions (seeded per episode; `LearnedController`);
    `guard=True` puts the safety guard (`lognav.sim.guard`) behind it. `accel_limits` (m/s^2, rad/s^2): the
    worlds limit each robot's acceleration (`World(accel_limits=...)`, the paper simulator's physics; None:
    Table II's worlds, commands apply at once).

    Returns `{"controller", "privileged", "episodes", "seed", "metrics": {scenario: metrics}, "files",
    "markdown"}`. In `out`: `eval_<controller>.csv`, `eval_<controller>.json` and one
    `<scenario>_<controller>_trajectories.png` per scenario (its first episode).
    """
    from tqdm import tqdm

    from lognav.eval.controllers import LearnedController, make_controller
    from lognav.eval.render import save_trajectories
    from lognav.eval.runner import evaluate
    from lognav.sim.world import check_accel_limits

    accel_limits = check_accel_limits(accel_limits)
    options = None if accel_limits is None else {"accel_limits": accel_limits}
    ctrl = make_controller(spec, deterministic=deterministic, torch_threads=torch_threads, guard=guard)
    metrics, files = {}, []
    out_dir = Path(out) if out is not None else None
    with tqdm(
        total=episodes * len(scenarios), desc=f"eval {ctrl.name}", unit="ep", disable=not progress
    ) as bar:
        for sc in scenarios:
            bar.set_postfix_str(str(sc))
            res = evaluate(
                ctrl,
                sc,
                episodes,
                seed,
                progress=False,
                bar=bar,
                keep_first_trails=out_dir is not None,
                world_options=options,
            )
            metrics[res.scenario] = res.metrics
            if out_dir is not None and res.snapshot is not None:
                png = out_dir / f"{res.scenario}_{ctrl.name}_trajectories.png"
                files.append(
                    str(save_trajectories(res.snapshot, res.trails, png, f"{ctrl.name} seed {seed}"))
                )
    privileged = bool(getattr(ctrl, "privileged", False))
    sampled = not deterministic and isinstance(ctrl, LearnedController)
    md = eval_markdown(metrics, ctrl.name, episodes, seed, privileged, sampled, accel_limits)
    result = {
        "controller": ctrl.name,
        "privileged": privileged,
        "episodes": episodes,
        "seed": seed,
        "actions": "sampled" if sampled else "mean",
        "metrics": metrics,
        "markdown": md,
    }
    if out_dir is not None:
        rows = [
            {"scenario": s, "controller": ctrl.name, **{k: m[k] for k in METRIC_KEYS}}
            for s, m in metrics.items()
        ]
        files.append(str(write_csv(out_dir / f"eval_{ctrl.name}.csv", rows)))
        files.append(
            str(
                write_json(
                    out_dir / f"eval_{ctrl.name}.json", {k: v for k, v in result.items() if k != "markdown"}
                )
            )
        )
    result["files"] = files
    return result
