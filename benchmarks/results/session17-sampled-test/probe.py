"""Session 17: which checkpoint three choices of best.pt keep, and how they score in Table II's protocol.

The choices: `mean` (the shipped rule: the best mean-action test reach, ties to the later epoch),
`sampled` (the same with the sampled test; rules.md) and `earliest` (the earliest checkpoint within
`EARLIEST_TOL` of the best mean-action test reach; rules-earliest.md).

1. `test`: re-run the in-training test (`lognav.train.quick_eval.reach_rate`, the config's
   `eval_scenarios`, 10 episodes each, seeds 1,000,000 + i) on every `RUN/tested/epoch_*.pt` with the
   protocol the run did not log (`--check`: the logged one too, which must give the logged ReachRate);
   cached in `test.json` (key `run|epoch|mean` or `run|epoch|sampled`).
2. `score`: each run's three choices, evaluated with `--sampled` actions over 50 episodes (seeds 0..49)
   on Env. b-e (Comb1) or Env. a (Comb2); cached in `score/<run>-<epoch>.json` (`lognav eval --json`'s metrics).
3. `report`: the method check (the re-run test equals the logged ReachRate), the choices and the paired
   changes against `mean`, as Markdown.

Usage: python probe.py test|score|report RUN... [--dir DIR]
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import yaml

from lognav.eval.paper import ENVS
from lognav.eval.reproduce import read_training_log

# The scenarios Table II tests each combination's models on (Comb1: Env. b-e; Comb2: Env. a).
COMB1, COMB2 = (
    [sc for e in ENVS.values() if e["combo"] == c for sc in e["scenarios"]] for c in ("comb1", "comb2")
)
MODES = ("mean", "sampled")
EARLIEST_TOL = 0.03
"""`earliest`: about 1.5 binomial standard errors of a 0.9 reach over the test's ~200 robot-episodes."""


def _config(run: Path) -> dict:
    return yaml.safe_load((run / "config.yaml").read_text())


def _logged(run: Path) -> dict[str, float]:
    """`{epoch_NNNN: ReachRate}` of the run's in-training tests."""
    log = read_training_log(run / "log.csv")
    return {
        f"epoch_{int(e):04d}": r
        for e, r in zip(log["epoch"], log["ReachRate"], strict=True)
        if math.isfinite(r)
    }


def _save(path: Path, obj) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(obj, indent=1))
    tmp.replace(path)


def _logged_mode(cfg: dict) -> str:
    return "sampled" if cfg.get("eval_sampled") else "mean"


def test(runs: list[Path], out: Path, check: bool = False) -> None:
    """Re-run the test with the protocol the run did not log (and, with `check`, the logged one too)."""
    import torch

    from lognav.policy.checkpoint import load_model
    from lognav.train.quick_eval import reach_rate

    torch.set_num_threads(1)
    cache = out / "test.json"
    res = json.loads(cache.read_text()) if cache.exists() else {}
    for run in runs:
        cfg = _config(run)
        logged_mode = _logged_mode(cfg)
        for c in sorted((run / "tested").glob("epoch_*.pt")):
            for mode in MODES:
                key = f"{run.name}|{c.stem}|{mode}"
                if key in res or (mode == logged_mode and not check):
                    continue
                t = time.time()
                model, _ = load_model(c)
                model.eval()
                res[key] = reach_rate(
                    model, cfg["eval_scenarios"], cfg["eval_episodes"], deterministic=mode == "mean"
                )
                print(key, round(res[key], 3), f"{time.time() - t:.1f}s", flush=True)
                _save(cache, res)


def best_epoch(reach: dict[str, float]) -> str:
    """The `epoch_NNNN` with the highest reach; ties go to the later epoch (the trainer's `>=`)."""
    return max(reach, key=lambda e: (round(reach[e], 9), e))


def test_reach(run: Path, out: Path) -> dict[str, dict[str, float]]:
    """`{mode: {epoch_NNNN: reach}}`: the logged test for the run's own protocol, the re-run for the other."""
    res = json.loads((out / "test.json").read_text())
    logged, logged_mode = _logged(run), _logged_mode(_config(run))
    return {
        m: dict(logged) if m == logged_mode else {e: res[f"{run.name}|{e}|{m}"] for e in logged}
        for m in MODES
    }


def earliest_near_best(reach: dict[str, float], tol: float = EARLIEST_TOL) -> str:
    """The earliest `epoch_NNNN` whose reach is within `tol` of the best."""
    top = max(reach.values())
    return min(e for e, r in reach.items() if r >= top - tol - 1e-9)


def choices(run: Path, out: Path) -> dict[str, str]:
    """`{"mean", "sampled", "earliest"}` -> the `epoch_NNNN` each choice keeps."""
    reach = test_reach(run, out)
    return {**{m: best_epoch(r) for m, r in reach.items()}, "earliest": earliest_near_best(reach["mean"])}


def scenarios_of(run: Path) -> list[str]:
    return COMB2 if "comb2" in _config(run)["name"] else COMB1


def score_value(metrics: dict, scenarios: list[str]) -> float:
    """Comb1: the mean Ar over Env. b-e; Comb2: Env. a's Ar pooled over robot-episodes."""
    if scenarios == COMB2:
        n = sum(metrics[s]["n_robot_episodes"] for s in scenarios)
        return sum(metrics[s]["Ar"] * metrics[s]["n_robot_episodes"] for s in scenarios) / n
    return sum(metrics[s]["Ar"] for s in scenarios) / len(scenarios)


def score(runs: list[Path], out: Path) -> None:
    from lognav.eval.metrics import jsonable
    from lognav.eval.report import run_eval

    (out / "score").mkdir(parents=True, exist_ok=True)
    for run in runs:
        for epoch in sorted(set(choices(run, out).values())):
            path = out / "score" / f"{run.name}-{epoch}.json"
            if path.exists():
                continue
            t = time.time()
            m = run_eval(
                str(run / "tested" / f"{epoch}.pt"),
                scenarios_of(run),
                50,
                0,
                None,
                progress=False,
                torch_threads=1,
                deterministic=False,
            )["metrics"]
            _save(path, jsonable(m))
            print(path.name, f"{time.time() - t:.0f}s", flush=True)


def report(runs: list[Path], out: Path) -> None:
    res = json.loads((out / "test.json").read_text())
    print(
        "| run | logged test | re-run equal to logged | mean choice (test reach) | score | sampled choice "
        "(sampled test reach) | score | change | earliest choice (test reach) | score | change |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    changes = {"sampled": [], "earliest": []}
    for run in runs:
        logged_mode = _logged_mode(_config(run))
        logged = _logged(run)
        rerun = {
            e: res[f"{run.name}|{e}|{logged_mode}"] for e in logged if f"{run.name}|{e}|{logged_mode}" in res
        }
        equal = sum(abs(v - logged[e]) < 5e-4 for e, v in rerun.items())
        reach, ch = test_reach(run, out), choices(run, out)
        sc = {}
        for m, e in ch.items():
            path = out / "score" / f"{run.name}-{e}.json"
            sc[m] = (
                score_value(json.loads(path.read_text()), scenarios_of(run))
                if path.exists()
                else float("nan")
            )
        cells = [run.name, logged_mode, f"{equal}/{len(rerun)}"]
        for m in ("mean", "sampled", "earliest"):
            test_mode = "sampled" if m == "sampled" else "mean"
            cells += [f"{ch[m][6:]} ({reach[test_mode][ch[m]]:.3f})", f"{sc[m]:.3f}"]
            if m != "mean":
                changes[m].append(sc[m] - sc["mean"])
                cells.append(f"{changes[m][-1]:+.3f}")
        print("| " + " | ".join(cells) + " |")
    for m, c in changes.items():
        print(f"\n{m}: mean paired change {sum(c) / len(c):+.3f}, lowest {min(c):+.3f}")


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("step", choices=["test", "score", "report"])
    p.add_argument("runs", type=Path, nargs="+")
    p.add_argument("--dir", type=Path, default=Path(__file__).parent)
    p.add_argument("--check", action="store_true", help="test: re-run the logged protocol too")
    a = p.parse_args()
    if a.step == "test":
        test(a.runs, a.dir, a.check)
    else:
        {"score": score, "report": report}[a.step](a.runs, a.dir)
