"""Session 39's tables: the Comb1 baselines under `crowd_walls16`, picked of four seeds as the log map is.

    python benchmarks/results/session39-comb1-crowd16/summarize.py \
        > benchmarks/results/session39-comb1-crowd16/summary.md

Reads the committed run folders only: this folder's `<method>_s<S>/` (config.yaml, log.csv and the Table II
evaluation `eval_sampled_50ep.json`: 50 episodes, sampled actions, on circle1 / circle2 / cross /
corridor), the log map's ten `crowd_walls16` draws of sessions 36 and 38 (through session 38's script) and,
shown only, the shipped config's draws of sessions 22-24 (Intel Xeon). The rule is `rules.md`.
"""

from __future__ import annotations

import importlib.util
import json
import math
import statistics
from pathlib import Path

from lognav.ship import pick_key

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent
METHODS = ("angular", "sensor", "gridmap")
SEEDS = (0, 1, 2, 3)
K_RULE = 4
SCENARIOS = ("circle1", "circle2", "cross", "corridor")
MARGIN = 0.05  # rules.md: ahead / behind by more than 0.05 on b-e
CORRIDOR_PASS = 0.2  # session 38's "passes the corridor"


def load(folder: str, name: str):
    """An earlier session's summarize.py as a module."""
    spec = importlib.util.spec_from_file_location(name, RESULTS / folder / "summarize.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def aav(run: Path) -> list[float]:
    """Aav (rad/s) of `run`'s Table II evaluation on circle1 / circle2 / cross / corridor."""
    scores = json.loads((run / "eval_sampled_50ep.json").read_text())
    return [scores[s]["Aav"] for s in SCENARIOS]


def the_pick(draws: list[dict]) -> dict:
    """rules.md's pick (`lognav pick`'s order, `lognav.ship.pick_key`) among `draws`."""
    return max(draws, key=lambda d: pick_key(d["score"]))


def wall_min(h, run: Path) -> float:
    """Training wall time of `run` in minutes (log.csv's last row)."""
    return float(h.s32.log_rows(run)[-1]["wall_time"]) / 60


def draws_table(h, name: str, draws: list[dict]) -> None:
    pick = the_pick(draws) if len(draws) == K_RULE else None
    print(f"\n### {name}: {len(draws)} draws\n")
    print("| seed | best test reach | mean test reach 100-250 | b-d | corridor | b-e | wall (min) | pick |")
    print("|---|---|---|---|---|---|---|---|")
    for d in draws:
        mark = "**pick**" if d is pick else ""
        print(
            f"| {d['seed']} | {d['best']:.3f} | {d['late']:.3f} | {d['bd']:.3f} | {d['e']:.3f} | {d['be']:.3f} "
            f"| {wall_min(h, d['run']):.1f} | {mark} |"
        )
    be = [d["be"] for d in draws]
    line = f"\nmean b-e {statistics.mean(be):.3f}"
    if len(draws) > 2:
        r = [statistics.correlation([d["best"] for d in draws], [d[k] for d in draws]) for k in ("bd", "be")]
        line += (
            f" (sd {statistics.stdev(be):.3f}); r of the best test reach with b-d {r[0]:.2f}, b-e {r[1]:.2f}"
        )
    print(line)


def noise_floor(log_std_w: float, w_max: float = 0.9) -> float:
    """Aav (rad/s) of the sampled command w = w_max clip(a, -1, 1) when the raw mean is 0 and a ~ N(0, s^2),
    s = exp(log_std_w): E[w_max min(s |Z|, 1)] = w_max (2 s (phi(0) - phi(1/s)) + 2 (1 - Phi(1/s)))."""
    s, t, z = math.exp(log_std_w), math.exp(-log_std_w), statistics.NormalDist()
    return w_max * (2 * s * (z.pdf(0.0) - z.pdf(t)) + 2 * (1 - z.cdf(t)))


def best_log_std_w(h, d: dict) -> float:
    """log.csv's log-std of w at the epoch of `d`'s best.pt (`lognav.ship.score_run`'s best epoch)."""
    row = next(r for r in h.s32.log_rows(d["run"]) if int(r["epoch"]) == d["score"].best_epoch)
    return float(row["log_std_w"])


def picks_table(h, rows: list[tuple[str, dict]]) -> None:
    print("\n## 2. The picks of seeds 0-3: Ar and Aav (rad/s) on Table II's scenarios\n")
    print("| method | pick | " + " | ".join(f"{s} Ar" for s in SCENARIOS) + " | b-d | b-e |")
    print("|---|---|---|---|---|---|---|---|")
    for name, d in rows:
        ar = json.loads((d["run"] / "eval_sampled_50ep.json").read_text())
        cells = " | ".join(f"{ar[s]['Ar']:.3f}" for s in SCENARIOS)
        print(f"| {name} | seed {d['seed']} | {cells} | {d['bd']:.3f} | {d['be']:.3f} |")
    heads = " | ".join(f"{s} Aav" for s in SCENARIOS)
    print(f"\n| method | pick | {heads} | log-std of w | Aav of the noise alone |")
    print("|---|---|---|---|---|---|---|---|")
    for name, d in rows:
        ls = best_log_std_w(h, d)
        cells = " | ".join(f"{a:.3f}" for a in aav(d["run"]))
        print(f"| {name} | seed {d['seed']} | {cells} | {ls:.3f} | {noise_floor(ls):.3f} |")
    print(
        "\nLog-std of w: the policy's learned (state-independent) log-std of the raw w at its best.pt; the last"
        "\ncolumn is the Aav that this noise alone gives around a zero mean (the same for every method)."
    )


def reading(name: str, pick: dict, logmap_pick: dict, logmap_worth: float) -> str:
    """rules.md's reading of baseline `name`'s pick against the log map's."""
    lead, lead_worth = logmap_pick["be"] - pick["be"], logmap_worth - pick["be"]
    if lead > MARGIN and lead_worth > 0:
        word = "log map ahead"
    elif lead < -MARGIN and lead_worth < -MARGIN:
        word = "log map behind"
    else:
        word = "level"
    return (
        f"- {name}: its pick (seed {pick['seed']}) b-e {pick['be']:.3f}; the log map's pick over seeds 0-3 "
        f"{lead:+.3f} on it, its worth over ten draws {lead_worth:+.3f}: **{word}** (one pick against one "
        "pick: a single draw of each pick)"
    )


def means_table(sets: dict[str, list[dict]]) -> None:
    """Beside the rule: the draws' means, and how many pass the corridor (Ar >= 0.2)."""
    print("\n| draws | n | mean b-d | mean corridor | corridor >= 0.2 | mean b-e |")
    print("|---|---|---|---|---|---|")
    for name, draws in sets.items():
        m = {k: statistics.mean(d[k] for d in draws) for k in ("bd", "e", "be")}
        passed = sum(d["e"] >= CORRIDOR_PASS for d in draws)
        print(f"| {name} | {len(draws)} | {m['bd']:.3f} | {m['e']:.3f} | {passed} | {m['be']:.3f} |")


def intel_runs(method: str) -> list[Path]:
    """Session 24's shipped-config draws of `method`, seeds 0-2 (Intel Xeon): seed 0 is session 23's re-ship
    run (the shipped Comb1 model), the log map's seeds 1-2 are session 22's, the baselines' session 24's."""
    seed0 = RESULTS / "session23-crowd12-confirm" / "reship-s0" / f"{method}-comb1"
    if method == "logmap":
        return [seed0] + [RESULTS / "session22-crowd12" / f"crowd12-comb1_s{s}" for s in (1, 2)]
    return [seed0] + [RESULTS / "session24-comb1-seeds" / f"{method}-comb1_s{s}" for s in (1, 2)]


def intel_shipped() -> None:
    """The shipped config's draws of every method on the Intel Xeon (another CPU: shown only)."""
    print("\n## 4. Shown, not compared: the shipped config's draws on the Intel Xeon (sessions 22-24)\n")
    print("| method | seeds | b-e per seed | mean b-e | mean corridor |")
    print("|---|---|---|---|---|")
    for method in ("logmap", *METHODS):
        ar = []
        for run in intel_runs(method):
            scores = json.loads((run / "eval_sampled_50ep.json").read_text())
            ar.append([scores[s]["Ar"] for s in SCENARIOS])
        be = [statistics.mean(a) for a in ar]
        corridor = statistics.mean(a[3] for a in ar)
        cells = " / ".join(f"{v:.3f}" for v in be)
        print(f"| {method} | 0, 1, 2 | {cells} | {statistics.mean(be):.3f} | {corridor:.3f} |")


CORRIDOR_FIELDS = ("Ar", "collision_robot", "collision_static", "timeout")


def corridor_line(name: str, runs: list[Path]) -> None:
    """One row of the corridor table: the means over `runs` of their corridor outcomes (robot-episodes)."""
    rows = [json.loads((r / "eval_sampled_50ep.json").read_text())["corridor"] for r in runs]
    cells = " | ".join(f"{statistics.mean(x[k] for x in rows):.3f}" for k in CORRIDOR_FIELDS)
    print(f"| {name} | {len(rows)} | {cells} |")


def corridor_table(sets: dict[str, list[dict]]) -> None:
    """Beside the rule: how each set of draws loses the corridor (means over its draws)."""
    print(
        "\n## 5. Beside the rule: how the corridor is lost (means over the draws, fractions of robot-episodes)\n"
    )
    print("| draws | n | Ar | robot contact | static contact | timeout |")
    print("|---|---|---|---|---|---|")
    for name, draws in sets.items():
        corridor_line(name, [d["run"] for d in draws])
    for method in ("logmap", *METHODS):
        corridor_line(f"{method}, shipped config, Intel Xeon (shown only)", intel_runs(method))


def main() -> None:
    s38 = load("session38-seed-pick", "s38")
    h = s38.Helpers()
    logmap = s38.recipes(h)["crowd16, AMD EPYC"]
    logmap_first = [d for d in logmap if d["seed"] in SEEDS]
    logmap_pick = the_pick(logmap_first)
    logmap_worth = s38.worth(logmap, K_RULE)[0]
    print("## 1. The draws under crowd_walls16 (AMD EPYC, 250 epochs)")
    draws_table(h, "log map, seeds 0-3 (session 36)", logmap_first)
    print(
        f"\nthe log map's worth under the pick of {K_RULE} over its ten draws (session 38): b-e {logmap_worth:.3f}"
    )
    methods = {}
    for m in METHODS:
        draws = [s38.draw(h, HERE / f"{m}_s{s}") for s in SEEDS]
        methods[m] = [d for d in draws if d]
        if methods[m]:
            draws_table(h, m, methods[m])
    complete = {m: d for m, d in methods.items() if len(d) == K_RULE}
    picks_table(h, [("logmap", logmap_pick)] + [(m, the_pick(d)) for m, d in complete.items()])
    print("\n## 3. The rule (rules.md), per baseline with its four draws in\n")
    for m in METHODS:
        if m in complete:
            print(reading(m, the_pick(complete[m]), logmap_pick, logmap_worth))
        else:
            print(f"- {m}: {len(methods[m])} of {K_RULE} draws, not read")
    sets = {"log map, seeds 0-3": logmap_first, "log map, seeds 0-9": logmap}
    means_table(sets | {m: d for m, d in methods.items() if d})
    intel_shipped()
    corridor_table({"log map, seeds 0-9": logmap} | {m: d for m, d in methods.items() if d})


if __name__ == "__main__":
    main()
