"""Encoder registry keyed by method name, and the observation builder the environments use."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from ._conventions import MAP_SIZE, N_BEAMS, N_RINGS, N_SECTORS
from .gridmap import grid_map, grid_map_codes
from .logmap import (
    log_map,
    log_map_360,
    log_map_360_codes,
    log_map_codes,
    log_map_linear,
    log_map_max,
    log_map_max_codes,
    log_map_paper,
    ring_image,
    ring_image_codes,
)
from .scan import angular, raw
from .stack import FrameStack, goal_features

N_FRAMES = 3
"""Frames stacked per observation (paper: 3)."""


@dataclass(frozen=True)
class Encoder:
    """One observation method.

    name: registry key; frame_shape: shape of one robot's frame; encode: ``(N, 960)`` scans in metres
    -> ``(N, *frame_shape)`` float32 in [0, 1]; encode_codes: for the map encoders, the same frames as
    uint8 codes (0 free, 1 obstacle, 2 unknown) for compact buffers (`from_codes` turns them back),
    None for range encoders and for maps with other values (`logmaplinear`, `logmappaper`);
    description: one line for help texts.
    """

    name: str
    frame_shape: tuple[int, ...]
    encode: Callable[[np.ndarray], np.ndarray]
    encode_codes: Callable[[np.ndarray], np.ndarray] | None = None
    description: str = ""
    is_map: bool = False

    @property
    def stores_codes(self) -> bool:
        """Whether buffers keep this encoder's frames as uint8 codes (else as floats)."""
        return self.encode_codes is not None

    def observation_space(self, n_frames: int = N_FRAMES, goal_frames: int = 1) -> spaces.Dict:
        """One robot's observation space: ``frames`` Box [0, 1] ``(n_frames, *frame_shape)`` float32 and
        ``goal`` Box ``(3 * goal_frames,)`` float32 (goal x, y in metres in the robot frame and its bearing
        in rad; stacked oldest first when ``goal_frames`` > 1)."""
        return spaces.Dict(
            {
                "frames": spaces.Box(0.0, 1.0, (n_frames, *self.frame_shape), np.float32),
                "goal": spaces.Box(-np.inf, np.inf, (3 * goal_frames,), np.float32),
            }
        )


def _map_encoder(
    name: str, encode, encode_codes, description: str, frame_shape=(MAP_SIZE, MAP_SIZE)
) -> Encoder:
    return Encoder(name, frame_shape, encode, encode_codes, description, is_map=True)


ENCODERS: dict[str, Encoder] = {
    "logmap": _map_encoder("logmap", log_map, log_map_codes, "logarithmic map (the paper's method)"),
    "logpolar": _map_encoder(
        "logpolar",
        ring_image,
        ring_image_codes,
        "ablation (ours): the log map's sector x ring image, before the Cartesian warp",
        frame_shape=(N_SECTORS, N_RINGS),
    ),
    "logmap360": _map_encoder(
        "logmap360",
        log_map_360,
        log_map_360_codes,
        "trial (ours): the log map with the 48 sectors spread over the whole disc (warpPolar's 360 deg)",
    ),
    "logmapmax": _map_encoder(
        "logmapmax",
        log_map_max,
        log_map_max_codes,
        "trial (ours): the log map with each pixel the max over every cell it overlaps",
    ),
    "logmaplinear": _map_encoder(
        "logmaplinear",
        log_map_linear,
        None,
        "trial: the log map warped with bilinear interpolation (grey levels, no codes)",
    ),
    "logmappaper": _map_encoder(
        "logmappaper",
        log_map_paper,
        None,
        "trial: the log map warped as the paper group's code does (360 deg, bilinear, radius 37 px)",
    ),
    "gridmap": _map_encoder(
        "gridmap", grid_map, grid_map_codes, "6 m egocentric grid map (map-based baseline, Chen et al.)"
    ),
    "sensor": Encoder(
        name="sensor", frame_shape=(N_BEAMS,), encode=raw, description="raw normalised scan (Fan et al.)"
    ),
    "angular": Encoder(
        name="angular",
        frame_shape=(N_SECTORS,),
        encode=angular,
        description="48 down-sampled ranges, normalised",
    ),
}
"""Observation methods by name: ``logmap``, ``logpolar``, ``logmap360``, ``logmapmax``, ``logmaplinear`` and
``logmappaper`` (our ablation and trials), ``gridmap``, ``sensor``, ``angular``. Map encoders without
``encode_codes`` (``logmaplinear``, ``logmappaper``) are stored as float frames."""


def get_encoder(method: str) -> Encoder:
    """The registered encoder for ``method``; a KeyError names the known methods."""
    try:
        return ENCODERS[method]
    except KeyError:
        raise KeyError(f"unknown observation method {method!r}; known: {', '.join(ENCODERS)}") from None


class ObservationBuilder:
    """Per-robot observations of one world: encoder frames stacked over time plus goal features.

    ``reset(scans, poses, goals)`` starts every robot's episode (its stack filled with the first
    frame); ``__call__(scans, poses, goals, reset_mask=None)`` appends the new frame (robots in
    ``reset_mask``, e.g. respawned ones, start a fresh stack). Both return
    ``{"frames": (N, n_frames, *frame_shape) float32 (oldest first), "goal": (N, 3 * goal_frames) float32}``.
    scans ``(N, 960)`` m, poses ``(N, 3)`` (x, y, theta), goals ``(N, 2)``, world frame.
    ``frame_stride``: steps between stacked frames (1: consecutive steps, the paper's stack).
    ``goal_frames``: how many goal vectors (`goal_features`, each in the robot's frame at its own step) are
    stacked, ``frame_stride`` steps apart, oldest first, the current one last (1: the current goal only,
    every shipped model; 3: the paper's code, DRL-Navigation's ``state_batch``, docs/decisions.md).
    """

    def __init__(
        self,
        method: str,
        n_robots: int,
        n_frames: int = N_FRAMES,
        frame_stride: int = 1,
        goal_frames: int = 1,
    ):
        self.encoder = get_encoder(method)
        self.method = method
        self.n_robots = int(n_robots)
        self.n_frames = int(n_frames)
        self.stack = FrameStack(self.n_frames, stride=int(frame_stride))
        if int(goal_frames) < 1:
            raise ValueError(f"goal_frames must be >= 1, got {goal_frames}")
        self.goal_frames = int(goal_frames)
        self.goal_stack = FrameStack(self.goal_frames, stride=int(frame_stride))

    @property
    def frame_stride(self) -> int:
        """Steps between the stacked frames (the stack's stride)."""
        return self.stack.stride

    @property
    def observation_space(self) -> spaces.Dict:
        """One robot's observation space (see `Encoder.observation_space`)."""
        return self.encoder.observation_space(self.n_frames, self.goal_frames)

    def _frames(self, scans: np.ndarray) -> np.ndarray:
        scans = np.asarray(scans)
        if scans.shape[0] != self.n_robots:
            raise ValueError(f"expected scans for {self.n_robots} robots, got shape {scans.shape}")
        return self.encoder.encode(scans)

    def reset(self, scans: np.ndarray, poses: np.ndarray, goals: np.ndarray) -> dict[str, np.ndarray]:
        """Observations at an episode start (every robot's stack = its first frame, repeated)."""
        frames = self.stack.reset(self._frames(scans))
        goal = self.goal_stack.reset(goal_features(poses, goals))
        return {"frames": frames, "goal": goal.reshape(len(goal), -1)}

    def __call__(
        self, scans: np.ndarray, poses: np.ndarray, goals: np.ndarray, reset_mask: np.ndarray | None = None
    ) -> dict[str, np.ndarray]:
        """Observations after a step; the first call without `reset` acts as a reset."""
        frames = self.stack.push(self._frames(scans), reset_mask)
        goal = self.goal_stack.push(goal_features(poses, goals), reset_mask)
        return {"frames": frames, "goal": goal.reshape(len(goal), -1)}
