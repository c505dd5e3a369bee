"""lognav.sim: the multi-robot lidar world (no learning code here)."""

from lognav.sim.constants import (
    BEAM_ANGLES,
    DT,
    GOAL_TOLERANCE,
    MAX_RANGE,
    N_BEAMS,
    ROBOT_RADIUS,
    V_MAX,
    W_MAX,
)
from lognav.sim.controllers import goal_seek
from lognav.sim.world import Geometry, StepResult, World

__all__ = [
    "BEAM_ANGLES",
    "DT",
    "GOAL_TOLERANCE",
    "MAX_RANGE",
    "N_BEAMS",
    "ROBOT_RADIUS",
    "V_MAX",
    "W_MAX",
    "Geometry",
    "StepResult",
    "World",
    "goal_seek",
]
