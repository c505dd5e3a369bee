"""Where the robots that fail Env. e (the corridor) end up, per policy.

For each policy, runs `lognav eval`'s corridor episodes (seeds 0 .. episodes-1) and sorts every robot that
did not arrive by where it was when it stopped (collision) or when time ran out (timeout):
- `mouth`: in its start room, within 1.2 m of the wall face beside the corridor's mouth (|y| > 0.6): the
  goal lies through that wall, and the robot must first move along it to the opening;
- `corridor`: inside the 3 m corridor (two robots meeting head-on there);
- `start room` / `goal room`: anywhere else in the room it started in / the room its goal is in.
A timed-out robot also counts as `standing` if it moved less than 0.3 m in the last 10 s.

Usage: python benchmarks/corridor_failures.py POLICY... [--episodes 50] [--threads 1] [--sampled]
Prints one Markdown table: per policy and outcome, the fraction of all robot-episodes in each zone.
The mean action by default (session 14's protocol); `--sampled` samples the actions as Table II does
(`lognav eval --sampled`: the same noise per episode seed).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.eval.report import markdown
from lognav.eval.runner import run_episode
from lognav.sim import World

HALF_LENGTH, HALF_WIDTH, MOUTH_DEPTH = 1.5, 0.6, 1.2  # corridor.yaml: x in [-1.5, 1.5], |y| <= 0.6 (m)
STANDING_WINDOW_S, STANDING_PATH_M = 10.0, 0.3
ZONES = ("mouth", "corridor", "start room", "goal room")


def zone(xy: np.ndarray, start_x: float) -> str:
    """The zone of a final position `(2,)` m, for a robot that started at `start_x` m."""
    x, y = xy
    if abs(x) < HALF_LENGTH:
        return "corridor"
    if np.sign(x) != np.sign(start_x):
        return "goal room"
    if abs(x) < HALF_LENGTH + MOUTH_DEPTH and abs(y) > HALF_WIDTH:
        return "mouth"
    return "start room"


def failures(policy: str, episodes: int, threads: int, sampled: bool = False) -> dict[tuple[str, str], int]:
    """`{(outcome, zone): robot count}` over the episodes, plus `("standing", zone)` and `("all", "")`."""
    world = World.from_scenario("corridor", seed=0)
    walls = {tuple(np.round(w, 6)) for w in world.walls}
    assert (-HALF_LENGTH, HALF_WIDTH, HALF_LENGTH, HALF_WIDTH) in walls, "corridor.yaml geometry changed"
    controller = make_controller(policy, deterministic=not sampled, torch_threads=threads)
    window = int(round(STANDING_WINDOW_S / world.dt))
    counts: dict[tuple[str, str], int] = {("all", ""): 0}
    for seed in range(episodes):
        rec, trails = run_episode(world, controller, seed, keep_trails=True)
        counts[("all", "")] += world.n
        start_x = trails[0, :, 0]
        for i in np.flatnonzero(~rec.arrived):
            last = min(int(rec.finish_step[i]), trails.shape[0] - 1)
            z = zone(trails[last, i], start_x[i])
            outcome = "timeout" if rec.timed_out[i] else "collision"
            counts[(outcome, z)] = counts.get((outcome, z), 0) + 1
            if rec.timed_out[i]:
                seg = trails[max(0, last - window) : last + 1, i]
                if np.sum(np.hypot(*np.diff(seg, axis=0).T)) < STANDING_PATH_M:
                    counts[("standing", z)] = counts.get(("standing", z), 0) + 1
    return counts


def label(policy: str) -> str:
    """A checkpoint's name for the table: `models/x.pt` -> x, `runs/y/best.pt` -> y/best."""
    p = Path(policy)
    return f"{p.parent.name}/{p.stem}" if p.stem in ("best", "latest") else p.stem


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policies", nargs="+", help=".pt / .onnx checkpoints")
    ap.add_argument("--episodes", type=int, default=50)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--sampled", action="store_true", help="sample the actions (Table II's protocol)")
    args = ap.parse_args()
    rows = []
    for p in args.policies:
        c = failures(p, args.episodes, args.threads, args.sampled)
        n = c[("all", "")]
        for outcome in ("timeout", "standing", "collision"):
            cells = [f"{c.get((outcome, z), 0) / n:.3f}" for z in ZONES]
            total = sum(c.get((outcome, z), 0) for z in ZONES) / n
            rows.append([label(p) if outcome == "timeout" else "", outcome, *cells, f"{total:.3f}"])
    print(markdown(["policy", "outcome", *ZONES, "all zones"], rows))
    print(
        f"\nfractions of all robot-episodes ({args.episodes} episodes x 6 robots per policy, "
        f"{'sampled actions' if args.sampled else 'mean action'}); "
        f"standing = a timeout that moved < {STANDING_PATH_M} m in its last {STANDING_WINDOW_S:.0f} s"
    )


if __name__ == "__main__":
    main()
