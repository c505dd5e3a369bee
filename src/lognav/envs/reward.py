"""The paper's reward (section III-B, DESIGN section 6), one function shared by the env and the trainer."""

from __future__ import annotations

import numpy as np

R_ARRIVE = 500.0
R_COLLISION = -500.0
R_STEP = -5.0
PROGRESS_GAIN = 200.0


def paper_reward(prev_goal_dist, goal_dist, arrived, collided) -> np.ndarray:
    """`(N,)` float32: +500 on arrival, -500 on collision, else 200 * (d_prev - d) - 5 (distances in m)."""
    progress = PROGRESS_GAIN * (np.asarray(prev_goal_dist) - np.asarray(goal_dist)) + R_STEP
    r = np.where(collided, R_COLLISION, np.where(arrived, R_ARRIVE, progress))
    return r.astype(np.float32)
