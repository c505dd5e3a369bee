"""Observation encoders (DESIGN section 5): pure, vectorised functions of ``(N, 960)`` scans in metres.

* `log_map` - the paper's logarithmic map, ``(N, 48, 48)``; `log_polar_rings` its ring image;
* `grid_map` - the map-based baseline, ``(N, 48, 48)``;
* `raw` / `angular` - normalised ranges ``(N, 960)`` / ``(N, 48)``; `downsample` the 48 sector minima;
* `FrameStack`, `goal_features`, `ObservationBuilder`, and the `ENCODERS` registry for the envs;
* `to_codes` / `from_codes` - uint8 codes (0 free, 1 obstacle, 2 unknown) of the map values.

Every encoder returns float32; maps hold 0.0 (free), 1.0 (obstacle), 0.5 (unknown).
"""

from ._conventions import (
    BEAM_ANGLES,
    CODE_FREE,
    CODE_OBSTACLE,
    CODE_UNKNOWN,
    FREE,
    MAP_SIZE,
    MAX_RANGE,
    N_BEAMS,
    N_RINGS,
    N_SECTORS,
    OBSTACLE,
    UNKNOWN,
)
from .encoders import ENCODERS, N_FRAMES, Encoder, ObservationBuilder, get_encoder
from .gridmap import cell_centres, grid_map, grid_map_codes
from .logmap import (
    log_map,
    log_map_codes,
    log_map_warppolar,
    pixel_geometry,
    pixel_points,
    pixel_sector_ring,
    rings_to_log_map,
)
from .scan import (
    angular,
    downsample,
    from_codes,
    log_polar_ring_codes,
    log_polar_rings,
    normalise,
    raw,
    ring_bounds,
    ring_index,
    to_codes,
)
from .stack import FrameStack, goal_features

__all__ = [
    "BEAM_ANGLES",
    "CODE_FREE",
    "CODE_OBSTACLE",
    "CODE_UNKNOWN",
    "ENCODERS",
    "FREE",
    "MAP_SIZE",
    "MAX_RANGE",
    "N_BEAMS",
    "N_FRAMES",
    "N_RINGS",
    "N_SECTORS",
    "OBSTACLE",
    "UNKNOWN",
    "Encoder",
    "FrameStack",
    "ObservationBuilder",
    "angular",
    "cell_centres",
    "downsample",
    "from_codes",
    "get_encoder",
    "goal_features",
    "grid_map",
    "grid_map_codes",
    "log_map",
    "log_map_codes",
    "log_map_warppolar",
    "log_polar_ring_codes",
    "log_polar_rings",
    "normalise",
    "pixel_geometry",
    "pixel_points",
    "pixel_sector_ring",
    "raw",
    "ring_bounds",
    "ring_index",
    "rings_to_log_map",
    "to_codes",
]
