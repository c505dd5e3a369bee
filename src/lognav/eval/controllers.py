"""What drives the robots during evaluation: one small interface, several implementations.

A controller has `name` (used in reports and file names), `privileged` (True when it reads more than the
robot's own lidar and goal, e.g. ORCA's true positions of the others), `reset(world)` called at every
episode start, and `act(world) -> (N, 2)` (v, w) called before every `world.step`.

`make_controller(spec)` builds one from what a user types: `goal-seek`, `orca`, a `.pt` checkpoint
(`lognav.policy.load_policy`) or an `.onnx` file (`lognav.deploy.load_onnx_policy`, once it exists).
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

import numpy as np

from lognav.errors import LognavError
from lognav.sim import goal_seek
from lognav.sim.guard import guard_commands


class Controller(Protocol):
    name: str
    privileged: bool

    def reset(self, world) -> None: ...

    def act(self, world) -> np.ndarray: ...


class PolicyLoadError(LognavError, ValueError):
    """A policy that cannot be used (missing or corrupt file, unknown spec); the message names the path."""


class GoalSeekController:
    """The scripted go-to-goal controller (`lognav.sim.goal_seek`): ignores obstacles; a floor, not a method."""

    name = "goal-seek"
    privileged = False

    def reset(self, world) -> None:
        pass

    def act(self, world) -> np.ndarray:
        return goal_seek(world.poses, world.goals)


class LearnedController:
    """A learned policy (`Policy.method`, `Policy.n_frames`, `Policy.act(obs, deterministic, rng)`) fed
    through `ObservationBuilder`, exactly as the environment feeds it: the stack is filled with the first
    frame at `reset`, and every `act` pushes the current frame.

    `deterministic=False` samples each raw action from the policy's Gaussian (as in training) instead of
    taking its mean. The noise is seeded per episode from `(SAMPLE_SEED, world.episode_seed)`, so a
    sampled evaluation repeats bit for bit and every policy meets the same cases.

    `guard=True` passes every command through `lognav.sim.guard.guard_commands` with the robot's goal
    (slow down where the goal is inside the turning circle or the arc nears a scan return; not the paper's
    method), as `lognav ros-node` does by default; the name gets ``+guard``.
    """

    privileged = False
    SAMPLE_SEED = 0x5A3D

    def __init__(self, policy, name: str, deterministic: bool = True, guard: bool = False):
        self.policy = policy
        self.name = name + ("+guard" if guard else "")
        self.deterministic = deterministic
        self.guard = guard
        self._builder = None
        self._fresh = True
        self._rng = np.random.default_rng(self.SAMPLE_SEED)

    def reset(self, world) -> None:
        from lognav.sensing import ObservationBuilder

        b = self._builder
        if b is None or b.n_robots != world.n:
            self._builder = ObservationBuilder(
                self.policy.method,
                world.n,
                int(self.policy.n_frames),
                int(self.policy.frame_stride),
                int(self.policy.goal_frames),
            )
        self._fresh = True
        if not self.deterministic and world.episode_seed is not None:
            self._rng = np.random.default_rng([self.SAMPLE_SEED, world.episode_seed])

    def act(self, world) -> np.ndarray:
        if self._fresh:
            obs = self._builder.reset(world.scans, world.poses, world.goals)
            self._fresh = False
        else:
            obs = self._builder(world.scans, world.poses, world.goals)
        if self.deterministic:
            a = self.policy.act(obs, deterministic=True)
        else:
            a = self.policy.act(obs, deterministic=False, rng=self._rng)
        a = np.asarray(a, dtype=np.float64)
        if a.shape != (world.n, 2):
            raise ValueError(
                f"policy {self.name} returned actions of shape {a.shape}, expected ({world.n}, 2)"
            )
        if self.guard:
            braking = {}
            if world.accel_limits is not None:  # a base that cannot stop at once: check as it will run
                braking = {"velocity": world.velocities, "accel": world.accel_limits}
            a = guard_commands(world.scans, a, goals=obs["goal"][:, -3:-1], **braking)
        return a


def _load_checkpoint(path: Path):
    try:
        from lognav.policy import load_policy
    except ImportError as e:  # the policy package arrives with the training issue
        raise PolicyLoadError(
            f"{path}: cannot load a checkpoint: lognav.policy is not available ({e})"
        ) from e
    return load_policy(path)


def _load_onnx(path: Path):
    try:
        import lognav.deploy as deploy
    except ImportError as e:
        raise PolicyLoadError(
            f"{path}: ONNX policies need lognav.deploy, which cannot be imported ({e})"
        ) from e
    load = getattr(deploy, "load_onnx_policy", None)
    if load is None:
        raise PolicyLoadError(
            f"{path}: ONNX policies are not supported yet: they need lognav.deploy.load_onnx_policy "
            "(the deployment issue: ONNX export and Controller); use the .pt checkpoint instead"
        )
    return load(path)


def make_controller(
    spec: str, deterministic: bool = True, torch_threads: int | None = 1, guard: bool = False
) -> Controller:
    """`goal-seek`, `orca`, or a path to a `.pt` checkpoint / `.onnx` file.

    A missing or unreadable file raises a ValueError (`lognav.policy.CheckpointError` or `PolicyLoadError`)
    whose message names the path and the problem. For a `.pt` checkpoint the process's torch threads are
    set to `torch_threads` (None: left alone): evaluation runs batches of at most 20 robots, where one
    thread is as fast as two on an idle 2-core machine and ~10x faster when the cores are shared
    (measured: 5 vs 50 ms per circle2 step for the log map). `deterministic=False` samples a learned
    policy's actions (`LearnedController`); ORCA and goal-seek are the same either way. `guard=True`
    puts `lognav.sim.guard` behind a learned policy (a ValueError for ORCA and goal-seek).
    """
    s = str(spec)
    if guard and s in ("goal-seek", "goal_seek", "goalseek", "orca"):
        raise PolicyLoadError(f"{s}: the guard is for learned policies (give a .pt or .onnx file)")
    if s in ("goal-seek", "goal_seek", "goalseek"):
        return GoalSeekController()
    if s == "orca":
        from lognav.baselines import OrcaController

        return OrcaController()
    path = Path(s)
    if not path.exists():
        raise PolicyLoadError(
            f"{path}: checkpoint not found (give a .pt checkpoint, an .onnx file, 'orca' or 'goal-seek')"
        )
    if path.is_dir():
        raise PolicyLoadError(f"{path}: is a directory, not a checkpoint file")
    if path.suffix.lower() == ".onnx":
        policy = _load_onnx(path)
    else:
        policy = _load_checkpoint(path)
        if torch_threads:
            import torch

            torch.set_num_threads(int(torch_threads))
    return LearnedController(policy, name=path.stem, deterministic=deterministic, guard=guard)
