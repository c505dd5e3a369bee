"""Where and from which side the robots of a policy collide in env_a_narrow (Table II's protocol: sampled).

For every robot that collided: its zone in env_a_narrow's geometry (channel x in [-2, 2], |y| <= 0.9;
`channel-wall` within 0.22 m of a channel wall, else `channel-mid`, where the random obstacles are; `mouth`
the 0.5 m in front of the channel's wall faces; `room` elsewhere), what it hit (static / robot), and the
bearing of the contact relative to its heading (deg; static: the direction of least clearance on a ring
2 cm outside the robot's disc; robot: the direction of the nearest other robot). The lidar covers
[-90, 90] deg.

Usage: python narrow_hits.py POLICY [--episodes 50]
"""

from __future__ import annotations

import argparse

import numpy as np

from lognav.baselines.orca import wrap_angle
from lognav.eval.controllers import make_controller
from lognav.eval.runner import run_episode
from lognav.sim import World
from lognav.sim.constants import HIT_ROBOT, HIT_STATIC

BEARING_BINS = (0, 30, 60, 90, 181)
CHANNEL_HALF_LENGTH, CHANNEL_HALF_WIDTH = 2.0, 0.9  # env_a_narrow.yaml: x in [-2, 2], |y| <= 0.9 (m)


def zone(x: float, y: float, radius: float) -> str:
    """The zone of a collided robot's centre (x, y) m in env_a_narrow (see the module docstring)."""
    if abs(x) < CHANNEL_HALF_LENGTH:
        return "channel-wall" if abs(y) > CHANNEL_HALF_WIDTH - radius - 0.05 else "channel-mid"
    if abs(x) < CHANNEL_HALF_LENGTH + 0.5 and abs(y) > CHANNEL_HALF_WIDTH - 0.2:
        return "mouth"
    return "room"


def contact_bearing(world, i: int) -> float:
    """|bearing| (deg) of robot i's contact relative to its heading."""
    x, y, th = world.poses[i]
    if world.collision_kind[i] == HIT_ROBOT:
        d = world.poses[:, :2] - world.poses[i, :2]
        dist = np.hypot(*d.T)
        dist[i] = np.inf
        j = int(np.argmin(dist))
        ang = np.arctan2(d[j, 1], d[j, 0])
    else:
        a = np.deg2rad(np.arange(0, 360, 2.0))
        ring = world.radius + 0.02
        pts = np.stack([x + ring * np.cos(a), y + ring * np.sin(a)], 1)
        ang = a[int(np.argmin(world.layout.clearance(pts)))]
    return float(abs(np.rad2deg(wrap_angle(ang - th))))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("policy")
    ap.add_argument("--episodes", type=int, default=50)
    args = ap.parse_args()
    world = World.from_scenario("env_a_narrow", seed=0)
    walls = {tuple(np.round(w, 6)) for w in world.walls}
    wall = (-CHANNEL_HALF_LENGTH, CHANNEL_HALF_WIDTH, CHANNEL_HALF_LENGTH, CHANNEL_HALF_WIDTH)
    assert wall in walls, "env_a_narrow.yaml geometry changed: update the zones"
    ctrl = make_controller(args.policy, deterministic=False, torch_threads=1)
    counts: dict[tuple, int] = {}
    total = 0
    for seed in range(args.episodes):
        rec, _ = run_episode(world, ctrl, seed)
        total += world.n
        for i in np.flatnonzero(rec.collided):
            kind = {HIT_STATIC: "static", HIT_ROBOT: "robot"}.get(int(rec.collision_kind[i]), "other")
            z = zone(*world.poses[i, :2], world.radius)
            b = contact_bearing(world, i)
            k = int(np.searchsorted(BEARING_BINS, b, side="right")) - 1
            bearing = f"{BEARING_BINS[k]}-{min(BEARING_BINS[k + 1], 180)}"
            for key in ((kind, z), (kind, "bearing " + bearing)):
                counts[key] = counts.get(key, 0) + 1
    print(f"{args.policy} on env_a_narrow: {args.episodes} episodes, {total} robot-episodes (sampled)")
    print("| hit | where / bearing (deg) | fraction of robot-episodes |\n|---|---|---|")
    for (kind, z), v in sorted(counts.items()):
        print(f"| {kind} | {z} | {v / total:.3f} |")


if __name__ == "__main__":
    main()
