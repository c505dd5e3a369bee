"""Where does a `std_mode: state` policy put its noise? The learned log-std against the gap to the nearest robot.

    python benchmarks/results/session37-state-std/probe_log_std.py RUN/best.pt [RUN/best.pt ...] \
        > benchmarks/results/session37-state-std/probe_log_std.md

Runs Table II's sampled protocol (`LearnedController`, the same seeded noise) on circle2, cross and the
corridor, `EPISODES` episodes each, and records, for every active robot at every step, the policy's
log-std (v, w), the gap to the nearest other robot (centre distance - 0.34 m; finished robots stay as
obstacles) and the mean action's speed. Prints the mean log-std per gap bin and per speed bin, per scenario,
with the share of robot-steps in each bin.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

from lognav.eval.controllers import LearnedController
from lognav.eval.metrics import nearest_gaps
from lognav.policy import load_policy, to_command
from lognav.sim import World
from lognav.sim.constants import ROBOT_RADIUS

SCENARIOS = ("circle2", "cross", "corridor")
EPISODES = 3
GAP_BINS = (0.0, 0.3, 0.8, 2.0, np.inf)  # gap to the nearest robot (m)
SPEED_BINS = (0.0, 0.1, 0.4, np.inf)  # the mean action's v (m/s): standing, slow, driving


class Recording:
    """The policy, passed through: `act` also keeps the log-std `(N, 2)` of the observation it was given."""

    def __init__(self, policy):
        self.policy = policy
        self.method, self.n_frames, self.frame_stride = policy.method, policy.n_frames, policy.frame_stride
        self.goal_frames = policy.goal_frames
        self.log_std = self.speed = None

    def act(self, obs: dict, deterministic: bool = True, rng=None) -> np.ndarray:
        with torch.no_grad():
            mean, ls = self.policy.model.mean_log_std(
                torch.as_tensor(np.asarray(obs["frames"], np.float32)),
                torch.as_tensor(np.asarray(obs["goal"], np.float32)),
            )
        self.log_std = np.broadcast_to(ls.numpy(), (obs["goal"].shape[0], 2))
        self.speed = to_command(mean.numpy())[:, 0]
        return self.policy.act(obs, deterministic=deterministic, rng=rng)


def record(policy, scenario: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(log-std `(M, 2)`, gap `(M,)` m, mean-action speed `(M,)` m/s) over the active robot-steps of
    `EPISODES` sampled episodes (seeds 0, 1, ...: the first episodes of Table II's)."""
    rec = Recording(policy)
    ctrl = LearnedController(rec, "probe", deterministic=False)
    world = World.from_scenario(scenario, seed=0)
    out_ls, out_gap, out_v = [], [], []
    for ep in range(EPISODES):
        world.reset(ep)
        ctrl.reset(world)
        while not world.done:
            act = ctrl.act(world)
            active = world.active.copy()
            out_ls.append(rec.log_std[active])
            out_gap.append(nearest_gaps(world.poses[:, :2], ROBOT_RADIUS)[active])
            out_v.append(rec.speed[active])
            world.step(act)
    return np.concatenate(out_ls), np.concatenate(out_gap), np.concatenate(out_v)


def cells(ls: np.ndarray, key: np.ndarray, bins) -> list[str]:
    """Mean log-std of v / w (share of robot-steps) in each bin of `key`."""
    out = []
    for a, b in zip(bins[:-1], bins[1:], strict=True):
        m = (key >= a) & (key < b)
        out.append(f"{ls[m, 0].mean():.2f} / {ls[m, 1].mean():.2f} ({m.mean():.2f})" if m.any() else "-")
    return out


def main(paths: list[str]) -> None:
    heads = [f"gap {a}-{b} m" for a, b in zip(GAP_BINS[:-1], GAP_BINS[1:], strict=True)]
    heads += [f"speed {a}-{b} m/s" for a, b in zip(SPEED_BINS[:-1], SPEED_BINS[1:], strict=True)]
    print("| run | scenario | " + " | ".join(heads) + " | all |")
    print("|---|---|" + "---|" * (len(heads) + 1))
    for path in paths:
        policy = load_policy(path)
        for sc in SCENARIOS:
            ls, gap, speed = record(policy, sc)
            row = cells(ls, gap, GAP_BINS) + cells(ls, speed, SPEED_BINS)
            mean = f"{ls[:, 0].mean():.2f} / {ls[:, 1].mean():.2f}"
            print(f"| {Path(path).parent.name} | {sc} | " + " | ".join(row) + f" | {mean} |")
    print(
        "\nCells: mean log-std of v / w over the active robot-steps in the bin (share of robot-steps); gap: to"
        " the nearest robot's disc; speed: of the mean action."
    )


if __name__ == "__main__":
    main(sys.argv[1:])
