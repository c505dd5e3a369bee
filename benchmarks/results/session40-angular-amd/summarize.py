"""Session 40's side check: the shipped Comb1 config's angular map on the AMD EPYC, against its Intel Xeon draws
and its AMD draws under `crowd_walls16`.

    python benchmarks/results/session40-angular-amd/summarize.py \
        > benchmarks/results/session40-angular-amd/summary.md

Reads the committed run folders only: this folder's `angular-shipped_s<S>/` (config.yaml, log.csv, Table II
evaluation `eval_sampled_50ep.json`: 50 episodes, sampled, circle1 / circle2 / cross / corridor), session
39's angular draws under `crowd_walls16` (through session 39's script) and session 24's Intel draws of the
shipped config. The rule is `rules.md`.
"""

from __future__ import annotations

import importlib.util
import json
import statistics
from collections import defaultdict
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
SEEDS = (0, 1, 2)
LAST_SESSION = 40  # the survey reads folders of sessions up to this one, so later runs do not change it


def load(folder: str, name: str):
    """An earlier session's summarize.py as a module."""
    spec = importlib.util.spec_from_file_location(name, RESULTS / folder / "summarize.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def table(s39, h, name: str, runs: list[Path], wall: bool) -> list[list[float]]:
    """Print one set of draws (per seed: Ar on the four scenarios, b-d, b-e); returns their Ar lists."""
    print(f"\n### {name}: {len(runs)} draws\n")
    print("| seed | " + " | ".join(s39.SCENARIOS) + " | b-d | b-e |" + (" wall (min) |" if wall else ""))
    print("|---|---|---|---|---|---|---|" + ("---|" if wall else ""))
    rows = []
    for run in runs:
        ar, bd, be = h.s30.scores(json.loads((run / "eval_sampled_50ep.json").read_text()))
        seed = yaml.safe_load((run / "config.yaml").read_text())["seed"]
        cells = " | ".join(f"{a:.3f}" for a in ar)
        line = f"| {seed} | {cells} | {bd:.3f} | {be:.3f} |"
        if wall:
            line += f" {s39.wall_min(h, run):.1f} |"
        print(line)
        rows.append(ar)
    if rows:
        passed = sum(a[3] >= s39.CORRIDOR_PASS for a in rows)
        mean_be = statistics.mean(statistics.mean(a) for a in rows)
        mean_e = statistics.mean(a[3] for a in rows)
        print(
            f"\nmean b-e {mean_be:.3f}, mean corridor {mean_e:.3f}, corridor >= {s39.CORRIDOR_PASS} in {passed} "
            f"of {len(rows)}"
        )
    return rows


def reading(rows: list[list[float]], pass_at: float) -> str:
    """rules.md's reading of the AMD draws of the shipped angular config."""
    if len(rows) < len(SEEDS):
        return f"{len(rows)} of {len(SEEDS)} draws: not read"
    passed = sum(a[3] >= pass_at for a in rows)
    word = {0: "recipe", 1: "unclear"}.get(passed, "CPU")
    return f"{passed} of {len(SEEDS)} AMD draws pass the corridor: **{word}**"


def comb1_draws(s38) -> dict[str, list[dict]]:
    """Every committed Table II evaluation (`eval_sampled_50ep.json` beside a `config.yaml`) of a Comb1 model:
    trained on worlds that include a circle and no narrow channel, whatever the recipe, CPU or epochs, in the
    folders of sessions up to `LAST_SESSION`. Its corridor outcomes (fractions of robot-episodes), by method."""
    out = defaultdict(list)
    for ev in sorted(RESULTS.glob("**/eval_sampled_50ep.json")):
        cfg_path = ev.parent / "config.yaml"
        session = s38.session_number(ev.relative_to(RESULTS).parts[0])
        if not cfg_path.exists() or (session is not None and session > LAST_SESSION):
            continue
        cfg = yaml.safe_load(cfg_path.read_text())
        worlds = [Path(str(w["scenario"])).stem for w in cfg["scenarios"]]
        corridor = json.loads(ev.read_text()).get("corridor", {})
        if not any("circle" in w for w in worlds) or any("narrow" in w for w in worlds):
            continue
        if "collision_robot" not in corridor:
            continue
        out[cfg["method"]].append(corridor)
    return dict(sorted(out.items()))


def corridor_survey(s38, pass_at: float) -> None:
    print("\n## Beside the rule: how every committed Comb1 draw meets the corridor\n")
    print(
        "Means over the draws of each method (every recipe, CPU and session; fractions of robot-episodes);"
        "\nthe last column counts the draws where more than 0.3 of the robots touch another robot.\n"
    )
    print(
        f"| method | draws | Ar | passed (Ar >= {pass_at}) | robot contact | timeout | robot contact > 0.3 |"
    )
    print("|---|---|---|---|---|---|---|")
    for method, rows in comb1_draws(s38).items():
        m = {k: statistics.mean(r[k] for r in rows) for k in ("Ar", "collision_robot", "timeout")}
        passed = sum(r["Ar"] >= pass_at for r in rows)
        hit = sum(r["collision_robot"] > 0.3 for r in rows)
        print(
            f"| {method} | {len(rows)} | {m['Ar']:.3f} | {passed} | {m['collision_robot']:.3f} | {m['timeout']:.3f} "
            f"| {hit} |"
        )


def main() -> None:
    s39 = load("session39-comb1-crowd16", "s39")
    s38 = s39.load("session38-seed-pick", "s38")
    h = s38.Helpers()
    amd = [HERE / f"angular-shipped_s{s}" for s in SEEDS]
    amd = [r for r in amd if (r / "eval_sampled_50ep.json").exists()]
    print("## The shipped config's angular map (crowd_walls12 + circle, 250 epochs), Table II's protocol")
    rows = table(s39, h, "AMD EPYC (this session)", amd, wall=True)
    table(s39, h, "Intel Xeon (sessions 23-24), shown beside", s39.intel_runs("angular"), wall=False)
    crowd16 = [RESULTS / "session39-comb1-crowd16" / f"angular_s{s}" for s in (0, 1, 2, 3)]
    table(s39, h, "AMD EPYC under crowd_walls16 (session 39), shown beside", crowd16, wall=False)
    print("\n## The rule (rules.md)\n")
    print(reading(rows, s39.CORRIDOR_PASS))
    corridor_survey(s38, s39.CORRIDOR_PASS)


if __name__ == "__main__":
    main()
