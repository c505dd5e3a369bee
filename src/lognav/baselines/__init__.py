"""Classical baselines: ORCA through pyrvo (RVO2) with a differential-drive adapter (privileged)."""

from lognav.baselines.orca import (
    OrcaController,
    OrcaParams,
    circle_polygon,
    segment_rectangle,
    static_obstacle_polygons,
    unicycle_from_velocity,
)

__all__ = [
    "OrcaController",
    "OrcaParams",
    "circle_polygon",
    "segment_rectangle",
    "static_obstacle_polygons",
    "unicycle_from_velocity",
]
