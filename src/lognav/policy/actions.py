"""Mapping between the policy's raw Gaussian action a in R^2 and the robot command (v, w).

Decided: clip, then scale. v = V_MAX * (clip(a0, -1, 1) + 1) / 2 in [0, 0.6] m/s and
w = W_MAX * clip(a1, -1, 1) in [-0.9, 0.9] rad/s. PPO stores the raw a and its log-prob under
N(mean, std), so log-probs and ratios are exact (no change-of-variables term is needed: the clip is
applied to the environment command only, as in CleanRL's continuous PPO). A raw mean of 0 is
(0.3 m/s, 0 rad/s). The deterministic command is the mapped mean.
"""

from __future__ import annotations

import numpy as np

from lognav.sim.constants import V_MAX, W_MAX


def to_command(raw) -> np.ndarray:
    """`(N, 2)` raw actions -> `(N, 2)` float32 (v m/s, w rad/s) within the limits."""
    a = np.clip(np.asarray(raw, dtype=np.float32), -1.0, 1.0)
    return np.stack([V_MAX * (a[:, 0] + 1.0) / 2.0, W_MAX * a[:, 1]], axis=1).astype(np.float32)


def from_command(cmd) -> np.ndarray:
    """Inverse of `to_command` on the box: `(N, 2)` (v, w) -> raw actions in [-1, 1]^2."""
    c = np.asarray(cmd, dtype=np.float32)
    return np.stack([2.0 * c[:, 0] / V_MAX - 1.0, c[:, 1] / W_MAX], axis=1).astype(np.float32)
