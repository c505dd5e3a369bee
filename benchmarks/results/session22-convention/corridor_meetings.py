"""In Env. e, do the two groups meet inside the corridor, and where do the collisions happen?

For each episode (Table II's protocol: sampled actions, seeds 0..K-1): whether robots of both groups were
inside the corridor (|x| < 1.5 m) at the same step ("met inside"), and for each collided robot whether it
was inside the corridor. Robots 0-2 start in the left room, 3-5 in the right (corridor.yaml's groups).

Usage: python corridor_meetings.py POLICY... [--episodes 20]
"""

from __future__ import annotations

import argparse

import numpy as np

from lognav.eval.controllers import make_controller
from lognav.eval.metrics import aggregate
from lognav.eval.runner import run_episode
from lognav.sim import World

HALF_LENGTH = 1.5  # corridor.yaml: the corridor is |x| <= 1.5 m, |y| <= 0.6 m


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("policies", nargs="+")
    ap.add_argument("--episodes", type=int, default=20)
    args = ap.parse_args()
    print(
        "| policy | Ar | episodes where the groups met inside | Ar in those / in the others "
        "| collisions inside / outside |"
    )
    print("|---|---|---|---|---|")
    for pol in args.policies:
        ctrl = make_controller(pol, deterministic=False)
        world = World.from_scenario("corridor", seed=0)
        met, ar_met, ar_not, hit_in, hit_out, records = 0, [], [], 0, 0, []
        for s in range(args.episodes):
            rec, tr = run_episode(world, ctrl, s, keep_trails=True)
            records.append(rec)
            inside = np.abs(tr[:, :, 0]) < HALF_LENGTH  # (T + 1, 6)
            both = bool((inside[:, :3].any(axis=1) & inside[:, 3:].any(axis=1)).any())
            ar = float(world.arrived.mean())
            met += both
            (ar_met if both else ar_not).append(ar)
            for i in np.nonzero(world.collided)[0]:
                if abs(world.poses[i, 0]) < HALF_LENGTH:
                    hit_in += 1
                else:
                    hit_out += 1
        fmt = lambda v: f"{np.mean(v):.2f}" if v else "-"  # noqa: E731
        print(
            f"| {pol} | {aggregate(records)['Ar']:.3f} | {met} of {args.episodes} "
            f"| {fmt(ar_met)} / {fmt(ar_not)} | {hit_in} / {hit_out} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
