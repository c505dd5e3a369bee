"""Table II's episodes with the paper simulator's acceleration limits, for policies trained without them.

    python benchmarks/accel_limits.py models/logmap-comb1.pt ... [--episodes 50] [--sampled] [--json OUT]

The paper's simulator (`DRL-Navigation/img_env`, its footnote 1) limits each robot's acceleration:
|dv/dt| <= 2 m/s^2 and |dw/dt| <= 3 rad/s^2 (`speed_limiter_v` / `_w` in its `envs/cfg/circle.yaml`), so a
0.1 s step changes v by at most 0.2 m/s and w by at most 0.3 rad/s. Our worlds apply each command at once.
This script runs `lognav eval`'s episodes (seeds 0 .. episodes-1 per scenario, the same controller, torch on
one thread as Table II; `lognav.eval.runner.evaluate`) in worlds built with `World(accel_limits=(2.0,
3.0))` and prints Ar and Aav per scenario. `--check SCENARIO` also runs that scenario without limits, which
must equal `lognav eval` on the same machine.
"""

from __future__ import annotations

import argparse
import json

from lognav.eval.controllers import make_controller
from lognav.eval.runner import evaluate as run_eval

ACCEL_LIMITS = (2.0, 3.0)  # img_env: m/s^2 for v, rad/s^2 for w
SCENARIOS = ("circle1", "circle2", "cross", "corridor")


def evaluate(policy: str, scenario: str, episodes: int, sampled: bool, limits) -> dict:
    """`lognav eval`'s metrics of `episodes` episodes of `policy` on `scenario` with `limits` (None: none)."""
    ctl = make_controller(policy, deterministic=not sampled, torch_threads=1)
    options = {"accel_limits": limits} if limits is not None else None
    return run_eval(ctl, scenario, episodes, keep_first_trails=False, world_options=options).metrics


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--sampled", action="store_true", help="sample actions (Table II's protocol)")
    ap.add_argument("--check", help="also run this scenario without limits (equals lognav eval)")
    ap.add_argument("--json", help="write {policy: {scenario: metrics}} here")
    args = ap.parse_args()
    out = {}
    print("| policy | " + " | ".join(f"{s} Ar / Aav" for s in args.scenarios) + " |")
    print("|---|" + "---|" * len(args.scenarios))
    for p in args.policies:
        out[p] = {s: evaluate(p, s, args.episodes, args.sampled, ACCEL_LIMITS) for s in args.scenarios}
        if args.check:
            out[p][f"{args.check} (no limits)"] = evaluate(p, args.check, args.episodes, args.sampled, None)
        cells = " | ".join(f"{out[p][s]['Ar']:.3f} / {out[p][s]['Aav']:.3f}" for s in args.scenarios)
        print(f"| {p} | {cells} |", flush=True)
        if args.json:
            with open(args.json, "w") as f:
                json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
