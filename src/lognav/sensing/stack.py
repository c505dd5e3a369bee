"""Frame stacking per robot, goal features, and the observation builder used by the environments."""

from __future__ import annotations

import numpy as np


def goal_features(poses: np.ndarray, goals: np.ndarray) -> np.ndarray:
    """Goal in each robot's frame (paper's o_p): ``(N, 3)`` float32 ``(x, y, bearing)``.

    poses: ``(N, 3)`` world ``(x, y, theta)`` (m, m, rad); goals: ``(N, 2)`` world ``(x, y)`` (m).
    ``x`` is metres ahead, ``y`` metres to the left, ``bearing = atan2(y, x)`` in ``(-pi, pi]`` rad
    (0 = straight ahead, positive = to the left).
    """
    poses = np.asarray(poses, dtype=np.float64)
    goals = np.asarray(goals, dtype=np.float64)
    if poses.ndim != 2 or poses.shape[1] != 3 or goals.shape != (poses.shape[0], 2):
        raise ValueError(f"poses must be (N, 3) and goals (N, 2), got {poses.shape} and {goals.shape}")
    dx = goals[:, 0] - poses[:, 0]
    dy = goals[:, 1] - poses[:, 1]
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    x = c * dx + s * dy
    y = -s * dx + c * dy
    return np.stack([x, y, np.arctan2(y, x)], axis=1).astype(np.float32)


class FrameStack:
    """``k`` frames of each robot, ``stride`` steps apart, oldest first: ``frames[:, 0]`` oldest,
    ``frames[:, -1]`` newest (the current step).

    With ``stride`` s the stack keeps the last ``(k - 1) * s + 1`` frames and returns every s-th of
    them, the newest included (stride 1: the last ``k`` consecutive frames, the paper's stack).
    ``reset(frames, mask)`` fills the whole stack of the masked robots (all when ``mask`` is None) with
    their current frame, as at an episode start; ``push(frames, reset_mask)`` shifts every robot's
    history by one and appends the new frame, then resets the robots in ``reset_mask``. Both return a
    copy ``(N, k, *frame_shape)``. The first call allocates the buffer (``reset`` or ``push``, which
    then acts as a reset of every robot).
    """

    def __init__(self, k: int = 3, dtype=np.float32, stride: int = 1):
        if k < 1:
            raise ValueError("k must be >= 1")
        if stride < 1:
            raise ValueError("stride must be >= 1")
        self.k = int(k)
        self.stride = int(stride)
        self.length = (self.k - 1) * self.stride + 1
        self.dtype = np.dtype(dtype)
        self._buf: np.ndarray | None = None

    @property
    def frames(self) -> np.ndarray | None:
        """The live history ``(N, (k - 1) * stride + 1, *frame_shape)`` (not a copy), None before the
        first frame."""
        return self._buf

    def _out(self) -> np.ndarray:
        return self._buf[:, :: self.stride].copy()

    def _check(self, frames: np.ndarray) -> np.ndarray:
        frames = np.asarray(frames, dtype=self.dtype)
        if self._buf is not None and frames.shape != self._buf.shape[:1] + self._buf.shape[2:]:
            raise ValueError(f"frame shape {frames.shape} does not match the stack {self._buf.shape}")
        return frames

    def reset(self, frames: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        """Fill the stacks of the robots in ``mask`` (``(N,)`` bool; None = all) with ``frames[i]``."""
        frames = np.asarray(frames, dtype=self.dtype)
        if self._buf is None or mask is None:
            if self._buf is None or self._buf.shape[:1] + self._buf.shape[2:] != frames.shape:
                self._buf = np.empty((frames.shape[0], self.length, *frames.shape[1:]), dtype=self.dtype)
            self._buf[:] = frames[:, None]
        else:
            frames = self._check(frames)
            mask = np.asarray(mask, dtype=bool)
            self._buf[mask] = frames[mask][:, None]
        return self._out()

    def push(self, frames: np.ndarray, reset_mask: np.ndarray | None = None) -> np.ndarray:
        """Append ``frames`` ``(N, *frame_shape)``; robots in ``reset_mask`` restart with a full stack."""
        if self._buf is None:
            return self.reset(frames)
        frames = self._check(frames)
        if self.length > 1:
            self._buf[:, :-1] = self._buf[:, 1:]
        self._buf[:, -1] = frames
        if reset_mask is not None:
            mask = np.asarray(reset_mask, dtype=bool)
            if mask.any():
                self._buf[mask] = frames[mask][:, None]
        return self._out()
