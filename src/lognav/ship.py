"""Ship a trained run as a model: `models/<name>.{pt,onnx,csv,png,md}` (`lognav ship RUN_DIR`).

- `<name>.pt`: the run's best checkpoint as a policy-only record (policy network and log-std; no value
  network, no optimizer state: the sensor-level network is 15.9 MB with its critic), with the config,
  epoch, samples, wall time and test reach; readable by `lognav.policy.load_policy`, `lognav eval
  --policy` and `lognav export`. Training resumes from the run's latest.pt, not from this.
- `<name>.onnx`: `lognav export` of it (verified against torch).
- `<name>.csv` / `<name>.png`: the training log (one row per epoch) and its curves.
- `<name>.md`: the model card: config, seed, epochs, samples, wall time, hardware, curve, and the
  evaluation rows of this model in a `lognav reproduce` table (`--table reproduce/table2.json`);
  a `NOTES.md` in the run directory (what happened during the run) is copied into it.

This module sits on top of everything (train artefacts, eval tables, deploy export): nothing imports it
but the CLI.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import yaml

from lognav.errors import LognavError
from lognav.eval.paper import ENVS, METHOD_LABELS
from lognav.eval.report import markdown
from lognav.eval.reproduce import TABLE_HEADERS, curve_points, table_cells
from lognav.machine import describe, machine_info
from lognav.policy.checkpoint import architecture, atomic_torch_save, policy_record, read_checkpoint
from lognav.sim.constants import DT

SHIP_KEYS = ("config", "epoch", "samples", "wall_time", "best_reach", "last_reach")


class ShipError(LognavError, ValueError):
    """A run directory that cannot be shipped; the message names the path and what is missing."""


RETRAIN_NOTE = (
    "bit for bit on the CPU type that trained it; on another CPU a retrain is a fresh draw from the seed "
    "spread (README, Retraining)"
)


def stride_note(stride: int) -> str:
    """The card's words for the frame stride (nothing for the paper's consecutive frames)."""
    return "" if int(stride) == 1 else f" ({int(stride)} steps = {DT * int(stride):.1f} s apart)"


def squash_note(squash: str) -> str:
    """The card's words for the action mean's squash (nothing for the unbounded mean, every shipped model)."""
    return "" if squash == "none" else f", action mean squashed by a {squash} (inside the clip box)"


def goal_note(goal_frames: int) -> str:
    """The card's words for a stacked goal (nothing for the current goal only, every shipped model)."""
    return "" if int(goal_frames) == 1 else f", goal vector stacked over {int(goal_frames)} steps"


def trained_on(machines: list[dict] | None) -> str:
    """The card's words for the machines a run trained on (one record per `lognav train` call, resumes
    included; consecutive calls on the same machine are named once, from the first one's epoch)."""
    if not machines:
        return "not recorded (the run predates machine records, session 32)"
    parts: list[tuple[str, int]] = []
    for m in machines:
        line = describe(m)
        if not parts or parts[-1][0] != line:
            parts.append((line, m.get("from_epoch", 0)))
    return "; ".join(f"{line} from epoch {epoch}" for line, epoch in parts)


def read_log(path: Path) -> list[dict]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def tested_reach(rows: list[dict]) -> list[tuple[int, float]]:
    """(epoch, test reach) of the tested epochs of `read_log` rows (ReachRate is nan on the others)."""
    return [
        (int(float(r["epoch"])), float(r["ReachRate"]))
        for r in rows
        if r.get("ReachRate") not in (None, "", "nan")
    ]


PICK_LATE_FROM = 100
"""The pick's tie-break averages the test reach of the epochs from this one on (session 38's rule)."""


@dataclass(frozen=True)
class RunScore:
    """What the pick of seeds reads from one training run's log.csv (test reach: the in-training test's
    arrive rate, log.csv's `ReachRate`, the number best.pt is chosen by)."""

    run: Path
    seed: int
    best_reach: float
    best_epoch: int
    late_reach: float
    """mean test reach over the tested epochs from PICK_LATE_FROM on (over every tested epoch if none)"""


def score_run(run_dir: str | Path) -> RunScore:
    """The pick's reading of `run_dir` (its log.csv and config.yaml); raises ShipError naming the file."""
    run_dir = Path(run_dir)
    for f in ("log.csv", "config.yaml"):
        if not (run_dir / f).is_file():
            raise ShipError(f"{run_dir}: no {f}; is this a lognav training run directory?")
    tests = tested_reach(read_log(run_dir / "log.csv"))
    if not tests:
        raise ShipError(
            f"{run_dir}/log.csv: no tested epoch (ReachRate); the pick needs the in-training test"
        )
    epoch, best = max(tests, key=lambda t: (t[1], t[0]))  # ties to the later epoch, as best.pt
    late = [reach for e, reach in tests if e >= PICK_LATE_FROM] or [reach for _, reach in tests]
    seed = yaml.safe_load((run_dir / "config.yaml").read_text()).get("seed", 0)
    return RunScore(run_dir, int(seed), best, epoch, sum(late) / len(late))


def pick_key(score: RunScore) -> tuple[float, float, int]:
    """Session 38's order of draws, best last: the best test reach, then the late mean, then the lower seed."""
    return score.best_reach, score.late_reach, -score.seed


def pick(scores: list[RunScore]) -> RunScore:
    """Session 38's pick of seeds: the highest best test reach; ties to the higher late mean, then to the
    lower seed."""
    return max(scores, key=pick_key)


def _recipe(path: Path) -> dict:
    """A run's config.yaml as TrainConfig fields: a field an older run predates reads as its default. The
    scenario paths are not resolved, so runs compare from any working directory."""
    from lognav.train.config import ConfigError, load_config

    try:
        return load_config(path, resolve_scenarios=False).model_dump()
    except ConfigError as e:
        raise ShipError(f"{path}: not a lognav training config ({e})") from None


def pick_run(run_dirs: list[str | Path]) -> tuple[RunScore, list[RunScore]]:
    """(the pick, every run's score) among training runs of one recipe: their config.yaml may differ in
    the seed only (else ShipError naming the fields), so the pick compares draws, not recipes."""
    if not run_dirs:
        raise ShipError("pick: no run directories given")
    scores = [score_run(r) for r in run_dirs]
    configs = [_recipe(s.run / "config.yaml") for s in scores]
    for s, cfg in zip(scores[1:], configs[1:], strict=True):
        fields = sorted(k for k in cfg if k != "seed" and cfg[k] != configs[0][k])
        if fields:
            raise ShipError(
                f"pick: {scores[0].run} and {s.run} are not draws of one recipe (config fields differ: "
                f"{', '.join(fields)})"
            )
    return pick(scores), scores


def plot_run(rows: list[dict], path: Path, title: str) -> Path:
    """Training curves of one run: EpRet, training outcome rates and test reach rate per epoch."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def col(k):
        return [float(r[k]) if r.get(k) not in (None, "", "nan") else float("nan") for r in rows]

    ep = col("epoch")
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), dpi=90)
    axes[0].plot(ep, col("EpRet"), lw=1)
    axes[0].set_ylabel("EpRet (unscaled episode return)")
    for k, label in (
        ("TrainReach", "train reach"),
        ("TrainCollide", "train collide"),
        ("TrainTimeout", "train timeout"),
    ):
        axes[1].plot(ep, col(k), lw=0.8, alpha=0.6, label=label)
    test_epochs, test_reach = curve_points({"epoch": ep, "ReachRate": col("ReachRate")}, "ReachRate")
    if test_epochs:
        axes[1].plot(test_epochs, test_reach, "ko-", ms=3, lw=1.4, label="test reach (deterministic)")
    axes[1].set_ylabel("rate")
    axes[1].set_ylim(-0.02, 1.02)
    axes[1].legend(fontsize=7)
    for ax in axes:
        ax.set_xlabel("epoch")
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


EVAL_HEADING = "## Evaluation on the test scenarios"


def _table_protocol(doc: dict) -> str:
    if doc.get("actions") == "sampled":
        text = "`lognav reproduce --sampled`: actions sampled from the policy's Gaussian, seeded per episode"
    else:
        text = "`lognav reproduce`: the mean action"
    if doc.get("guard"):
        text += "; behind the safety guard (`--guard`, `lognav.sim.guard`; not the paper's method)"
    return text


def _eval_section(name: str, method: str, combo: str, tables: list[Path]) -> list[str]:
    """This model's rows (and ORCA's) of each `lognav reproduce` table2.json in `tables`, one block each;
    `method`: the Table II row (`logmap`, ...), not necessarily the checkpoint's encoder."""
    if not tables:
        return ["No evaluation table given (`lognav ship RUN_DIR --table reproduce/table2.json`)."]
    envs = [e for e, spec in ENVS.items() if spec["combo"] == combo]
    labels = {METHOD_LABELS[method], METHOD_LABELS[method] + " + guard", "ORCA (privileged)"}
    out: list[str] = []
    for table in tables:
        try:
            doc = json.loads(Path(table).read_text())
        except (OSError, ValueError) as e:
            raise ShipError(f"{table}: not a readable `lognav reproduce` table2.json ({e})") from e
        keep = [r for r in doc["rows"] if r["env"] in {f"Env. {e}" for e in envs} and r["method"] in labels]
        if out:
            out.append("")
        if not keep:
            out.append(f"`{table}` has no rows for {name}.")
            continue
        first, n = doc.get("seed", 0), doc.get("episodes")
        seeds = f"{n} episodes, seeds {first}..{first + n - 1}" if n else "seeds 0..N-1"
        out += [
            f"From `{table}` ({_table_protocol(doc)}; {seeds} per scenario; ORCA rows for reference).",
            "",
            markdown(TABLE_HEADERS, [table_cells(r) for r in keep]),
        ]
    return out


def refresh_card_evaluation(card: str | Path, tables: list[str | Path]) -> Path:
    """Rewrite the evaluation section of a shipped model card `models/<method>-<combo>.md` from `tables`
    (`lognav reproduce` table2.json files), leaving the rest of the card as it is."""
    card = Path(card)
    if not card.is_file():
        raise ShipError(f"{card}: no model card")
    text = card.read_text()
    name = card.stem
    try:
        method, combo = name.rsplit("-", 1)
    except ValueError:
        raise ShipError(f"{card}: a card is named <method>-<combo>.md") from None
    if combo not in {spec["combo"] for spec in ENVS.values()} or method not in METHOD_LABELS:
        raise ShipError(f"{card}: unknown method or combination in the name {name!r}")
    start = text.find(EVAL_HEADING)
    if start < 0:
        raise ShipError(f"{card}: no '{EVAL_HEADING}' section")
    end = text.find("\n## ", start + len(EVAL_HEADING))
    section = "\n".join(
        [EVAL_HEADING, "", *_eval_section(name, method, combo, [Path(t) for t in tables]), ""]
    )
    card.write_text(text[:start] + section + (text[end:] if end >= 0 else "\n"))
    return card


def ship(
    run_dir: str | Path,
    models_dir: str | Path = "models",
    table: str | Path | list[str | Path] | None = None,
    export: bool = True,
) -> dict:
    """Write `models_dir/<name>.{pt,onnx,csv,png,md}` from `run_dir` (its best.pt and log.csv); the card's
    evaluation holds this model's rows of each `lognav reproduce` table2.json in `table` (one or a list).

    Returns `{"name", "files", "best_epoch", "epochs", ...}`; raises ShipError naming what is missing.
    """
    run_dir, models_dir = Path(run_dir), Path(models_dir)
    tables = [] if table is None else [Path(t) for t in ([table] if isinstance(table, str | Path) else table)]
    for f in ("best.pt", "latest.pt", "log.csv", "config.yaml"):
        if not (run_dir / f).is_file():
            raise ShipError(f"{run_dir}: no {f}; is this a lognav training run directory?")
    best = read_checkpoint(run_dir / "best.pt")
    latest = read_checkpoint(run_dir / "latest.pt")
    cfg = best.get("config") or {}
    name, method = cfg.get("name"), best["method"]
    if not name or "-" not in name:
        raise ShipError(f"{run_dir}/best.pt: config name '{name}' is not '<method>-<combo>'")
    # the name's method is the Table II row the model fills; the checkpoint's is the encoder that serves it
    # (a variant of the row's, e.g. `logmappaper` for the logarithmic map)
    row, combo = name.rsplit("-", 1)
    if row not in METHOD_LABELS:
        row = method  # a trial's own name (e.g. `crowd12-comb1`): its encoder names the row, as before
    if row not in METHOD_LABELS:
        raise ShipError(
            f"{run_dir}/best.pt: config name '{name}' names no Table II method "
            f"({', '.join(METHOD_LABELS)}); the model's encoder is '{method}', so nothing was shipped"
        )
    rows = read_log(run_dir / "log.csv")
    hw = machine_info()
    models_dir.mkdir(parents=True, exist_ok=True)

    # the network's keyword arguments, tuples stored as lists as in every saved record
    arch = {k: list(v) if isinstance(v, tuple) else v for k, v in architecture(best).items()}
    rec = policy_record({"format": best["format"], "model": best["model"]} | arch)
    rec.update({k: best.get(k) for k in SHIP_KEYS})
    rec["shipped"] = {
        "run": str(run_dir),
        "epochs_trained": latest["epoch"],
        "samples_trained": latest["samples"],
        "wall_time_trained": latest["wall_time"],
        "hardware": hw,
        "trained_on": latest.get("machines"),
    }
    files = [atomic_torch_save(rec, models_dir / f"{name}.pt")]
    onnx_info = None
    if export:
        from lognav.deploy.export import export_onnx

        onnx_info = export_onnx(models_dir / f"{name}.pt", models_dir / f"{name}.onnx")
        files.append(Path(onnx_info["path"]))
    tmp = models_dir / f".{name}.csv.tmp"
    shutil.copyfile(run_dir / "log.csv", tmp)
    os.replace(tmp, models_dir / f"{name}.csv")
    files.append(models_dir / f"{name}.csv")
    files.append(plot_run(rows, models_dir / f"{name}.png", f"{name}: training (seed {cfg.get('seed')})"))

    tests = tested_reach(rows)
    sizes = {p.name: p.stat().st_size for p in files if p.is_file()}
    test_actions = "sampled" if cfg.get("eval_sampled") else "deterministic"
    card = [
        f"# {name}: {METHOD_LABELS[row]} policy trained on {combo.capitalize()}",
        "",
        f"- files: {', '.join(f'`{k}` ({v / 1e6:.2f} MB)' for k, v in sizes.items())}, `{name}.md`",
        f"- method `{method}`{'' if method == row else f' (serving Table II row `{row}`)'}, frames "
        f"{best['n_frames']} x {tuple(best['frame_shape'])}"
        f"{stride_note(best.get('frame_stride', 1))}, CNN channels "
        f"{tuple(best['channels'])}{squash_note(best.get('mean_squash', 'none'))}"
        f"{goal_note(best.get('goal_frames', 1))}",
        f"- seed {cfg.get('seed')}; trained {latest['epoch']} epochs = {latest['samples']:,} samples in "
        f"{latest['wall_time'] / 60:.1f} min of training wall time (test episodes included)",
        f"- shipped checkpoint: epoch {best['epoch']} ({best['samples']:,} samples, "
        f"{best['wall_time'] / 60:.1f} min), the best in-training test reach rate "
        f"{best['best_reach']:.3f} on {', '.join(cfg.get('eval_scenarios') or [])} "
        f"({cfg.get('eval_episodes')} {test_actions} episodes each, every {cfg.get('eval_every')} epochs)",
        "- hardware (the machine that ran `lognav ship`): "
        f"{hw['cpu']}, {hw['logical_cores']} logical cores, {hw['gpu']}; Python {hw['python']}, "
        f"torch {hw['torch']}; PPO update on {cfg.get('device', 'cpu')}, bf16 autocast "
        f"{'on' if cfg.get('bf16') else 'off'}",
        f"- trained on: {trained_on(latest.get('machines'))}",
        f"- retrain: `lognav train --config configs/{name}.yaml` (then `lognav ship runs/{name}`); {RETRAIN_NOTE}",
    ]
    if onnx_info:
        card.append(
            f"- ONNX export: max |onnx - torch| {onnx_info.get('max_abs_diff_command', float('nan')):.2g} "
            "on the command"
        )
    if cfg.get("curriculum"):
        cur = cfg["curriculum"]
        card.append(
            f"- curriculum: {', '.join(w['scenario'] for w in cur['early'])} until epoch {cur['switch_epoch']}, "
            f"then {', '.join(w['scenario'] for w in cfg['scenarios'])}"
        )
    pre = latest.get("pretrained")
    if pre:
        card.append(
            f"- imitation warm start (config `pretrain`) before epoch 1: {pre['samples']:,} ORCA robot-steps "
            f"({pre['episodes']} episodes, {pre['arrived']} of {pre['robot_episodes']} robots arrived and were "
            f"kept), {pre['passes']} cloning passes, final cloning loss {pre['bc_loss']:.3f}, "
            f"{pre['total_s'] / 60:.1f} min (included in the wall time above)"
        )
        pc = cfg.get("pretrain") or {}
        critic_epochs = pc.get("critic_epochs", 0)
        if critic_epochs:
            card.append(
                f"- critic warm-up: PPO epochs 1-{critic_epochs} fit the value network only (policy frozen)"
            )
        if pc.get("bc_coef"):
            card.append(
                f"- cloning term in the PPO loss (`pretrain.bc_coef`): weight {pc['bc_coef']:g} after the critic "
                f"warm-up, falling linearly to 0 at epoch {pc.get('bc_until') or cfg['epochs']}"
            )
    if cfg.get("anneal_lr"):
        card.append("- learning rates annealed linearly to 1/epochs of their Table I values (`anneal_lr`)")
    if cfg.get("lr_step_epoch") is not None:
        card.append(
            f"- policy learning rate x{cfg['lr_step_factor']:g} from epoch {cfg['lr_step_epoch']} on "
            "(`lr_step_epoch`; the critic's is unchanged)"
        )
    notes = run_dir / "NOTES.md"
    if notes.is_file():
        card += ["", "## Notes on this run", "", notes.read_text().strip()]
    card += [
        "",
        "## Training curve",
        "",
        f"![training curve]({name}.png)",
        "",
        f"Per-epoch log: [`{name}.csv`]({name}.csv). In-training test reach rate by epoch: "
        + ", ".join(f"{e}: {r:.2f}" for e, r in tests),
        "",
        EVAL_HEADING,
        "",
        *_eval_section(name, row, combo, tables),
        "",
        "## Config",
        "",
        "```yaml",
        yaml.safe_dump(cfg, sort_keys=False).rstrip(),
        "```",
        "",
    ]
    (models_dir / f"{name}.md").write_text("\n".join(card))
    files.append(models_dir / f"{name}.md")
    return {
        "name": name,
        "files": [str(p) for p in files],
        "best_epoch": best["epoch"],
        "epochs": latest["epoch"],
        "best_reach": best["best_reach"],
    }
