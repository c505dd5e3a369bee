"""Scenario files: YAML data validated by pydantic models, with errors that name file, field and reason.

A scenario describes one family of episodes: the world bounds and walls, fixed and random obstacles, how
robots get their starts and goals, pedestrians (any timed dynamic obstacle), the time limit and lidar
options. All lengths are metres, angles radians, times seconds. See the shipped files for examples.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from lognav.errors import LognavError

SCENARIO_DIR = Path(__file__).resolve().parent


class ScenarioError(LognavError, ValueError):
    """A scenario file that cannot be used; the message names the file, the field and the reason."""


Point = tuple[float, float]
Rect = tuple[float, float, float, float]
Range = tuple[float, float]


def _check_rect(r: Rect) -> Rect:
    if not (r[0] < r[2] and r[1] < r[3]):
        raise ValueError(
            f"rectangle {list(r)} must be [xmin, ymin, xmax, ymax] with xmin < xmax, ymin < ymax"
        )
    return r


def _check_range(r: Range) -> Range:
    if r[0] > r[1]:
        raise ValueError(f"range {list(r)} must be [low, high] with low <= high")
    return r


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class CircleObstacle(_Strict):
    shape: Literal["circle"]
    center: Point
    radius: float = Field(gt=0)


class RectangleObstacle(_Strict):
    shape: Literal["rectangle"]
    center: Point
    size: tuple[float, float] = Field(description="full width and height (m) before rotation")
    angle: float = 0.0

    @field_validator("size")
    @classmethod
    def _positive(cls, v):
        if min(v) <= 0:
            raise ValueError("width and height must be > 0")
        return v


class PolygonObstacle(_Strict):
    shape: Literal["polygon"]
    vertices: list[Point] = Field(min_length=3)

    @field_validator("vertices")
    @classmethod
    def _convex(cls, v):
        from lognav.sim.geometry import is_convex

        if not is_convex(v):
            raise ValueError("polygon vertices must form a convex polygon, in order")
        return v


FixedObstacle = Annotated[CircleObstacle | RectangleObstacle | PolygonObstacle, Field(discriminator="shape")]


class ShapeMix(_Strict):
    """Relative weights of the random obstacle shapes."""

    circle: float = Field(default=1.0, ge=0)
    rectangle: float = Field(default=1.0, ge=0)
    polygon: float = Field(default=1.0, ge=0)

    @model_validator(mode="after")
    def _some(self):
        if self.circle + self.rectangle + self.polygon <= 0:
            raise ValueError("at least one shape weight must be > 0")
        return self


class RandomObstacles(_Strict):
    """`count` obstacles of random shape, size and rotation, uniformly placed in `region`."""

    count: int = Field(ge=0)
    shapes: ShapeMix = ShapeMix()
    size: Range = Field(description="circumradius range (m): circle radius, half-diagonal of rectangles")
    region: Rect
    clearance: float = Field(default=0.3, ge=0, description="minimum gap between obstacles (m)")
    wall_clearance: float | None = Field(
        default=None, ge=0, description="obstacle-wall gap (m); default clearance"
    )
    aspect: Range | None = Field(
        default=None,
        description="range of a rectangle's short/long side ratio, in (0, 1]; default (0.41, 1) "
        "(long thin rectangles - wall pieces - need e.g. (0.05, 0.15))",
    )

    _rect = field_validator("region")(classmethod(lambda cls, v: _check_rect(v)))

    @field_validator("aspect")
    @classmethod
    def _aspect(cls, v):
        if v is not None:
            _check_range(v)
            if v[0] <= 0 or v[1] > 1:
                raise ValueError("aspect (short/long side ratio) must lie in (0, 1]")
        return v

    @field_validator("size")
    @classmethod
    def _size(cls, v):
        _check_range(v)
        if v[0] <= 0:
            raise ValueError("sizes must be > 0")
        return v


class RobotGroup(_Strict):
    count: int = Field(ge=1)
    start_region: Rect
    goal_region: Rect

    _rects = field_validator("start_region", "goal_region")(classmethod(lambda cls, v: _check_rect(v)))


class Robots(_Strict):
    """How robots get their starts and goals.

    placement:
      random: `count` robots, starts uniform in `start_region`, goals uniform in `goal_region`.
      circle: `count` robots evenly spaced (plus `angle_jitter`) on a circle of radius in `radius`
              around `center`, each goal antipodal (the line start-goal crosses the centre).
      groups: each group's robots start in its `start_region` and go to its `goal_region`.
      fixed:  explicit `starts` (x, y, theta) and `goals` (x, y).
    """

    placement: Literal["random", "circle", "groups", "fixed"]
    count: int | None = Field(default=None, ge=1)
    start_region: Rect | None = None
    goal_region: Rect | None = None
    center: Point = (0.0, 0.0)
    radius: Range | None = None
    angle_jitter: float = Field(default=0.0, ge=0)
    groups: list[RobotGroup] | None = None
    starts: list[tuple[float, float, float]] | None = None
    goals: list[Point] | None = None
    min_separation: float = Field(default=0.6, ge=0, description="between robot starts and between goals (m)")
    min_goal_distance: float = Field(default=1.0, ge=0, description="minimum start-goal distance (m)")
    max_goal_distance: float = Field(
        default=float("inf"), gt=0, description="maximum start-goal distance (m)"
    )
    obstacle_clearance: float = Field(
        default=0.2, ge=0, description="gap robot disc - obstacle at start/goal"
    )
    heading: Literal["random", "toward_goal"] = "random"
    heading_noise: float = Field(default=0.0, ge=0, description="std of the heading around the goal (rad)")

    @model_validator(mode="after")
    def _fields_for_placement(self):
        need = {
            "random": ("count", "start_region", "goal_region"),
            "circle": ("count", "radius"),
            "groups": ("groups",),
            "fixed": ("starts", "goals"),
        }[self.placement]
        for name in need:
            if getattr(self, name) is None:
                raise ValueError(f"placement '{self.placement}' needs field '{name}'")
        for name in ("start_region", "goal_region"):
            if getattr(self, name) is not None:
                _check_rect(getattr(self, name))
        if self.radius is not None:
            _check_range(self.radius)
            if self.radius[0] <= 0:
                raise ValueError("circle radius must be > 0")
        if self.min_goal_distance > self.max_goal_distance:
            raise ValueError("min_goal_distance must be <= max_goal_distance")
        if self.placement == "fixed" and len(self.starts) != len(self.goals):
            raise ValueError(f"{len(self.starts)} starts but {len(self.goals)} goals")
        return self

    @property
    def n_robots(self) -> int:
        if self.placement == "groups":
            return sum(g.count for g in self.groups)
        if self.placement == "fixed":
            return len(self.starts)
        return self.count


class Pedestrian(_Strict):
    """A disc that appears at `appear_at` seconds at its first waypoint and walks the polyline at `speed`.

    It stops at the last waypoint (it stays there as an obstacle) unless `loop` is true, in which case it
    walks back to the first waypoint and around again. Thrown boxes and people who block a passage are
    pedestrians with two waypoints and a schedule.
    """

    radius: float = Field(default=0.25, gt=0)
    waypoints: list[Point] = Field(min_length=1)
    speed: float = Field(default=1.0, ge=0)
    appear_at: float = Field(default=0.0, ge=0)
    loop: bool = False


class Lidar(_Strict):
    noise_std: float = Field(default=0.0, ge=0, description="Gaussian range noise std (m)")
    dropout: float = Field(default=0.0, ge=0, le=1, description="probability that a beam reads max range")


class Scenario(_Strict):
    name: str
    description: str = ""
    time_limit: float = Field(gt=0, description="episode length (s); robots still going then time out")
    bounds: Rect = Field(description="world extent [xmin, ymin, xmax, ymax] for sampling and plots (m)")
    boundary_walls: bool = Field(default=False, description="add the four edges of bounds as walls")
    walls: list[tuple[float, float, float, float]] = Field(default_factory=list)
    obstacles: list[FixedObstacle] = Field(default_factory=list)
    random_obstacles: list[RandomObstacles] = Field(default_factory=list)
    robots: Robots
    pedestrians: list[Pedestrian] = Field(default_factory=list)
    lidar: Lidar = Lidar()
    respawn: bool = Field(default=False, description="training: finished robots get a new start and goal")

    _rect = field_validator("bounds")(classmethod(lambda cls, v: _check_rect(v)))

    @property
    def n_robots(self) -> int:
        return self.robots.n_robots

    @property
    def n_obstacles(self) -> int:
        return len(self.obstacles) + sum(g.count for g in self.random_obstacles)


def _format_loc(loc) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part in ("circle", "rectangle", "polygon") and out.endswith("]"):
            continue  # discriminator tag pydantic inserts into the path
        else:
            out += ("." if out else "") + str(part)
    return out or "<top level>"


def available_scenarios() -> list[str]:
    """Names of the shipped scenario files, sorted."""
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def resolve_path(name_or_path: str | Path) -> Path:
    """Map a shipped scenario name or a path to a YAML file to an existing file path."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists():
        if not p.is_file():
            raise ScenarioError(f"{p}: scenario file not found")
        return p
    shipped = SCENARIO_DIR / f"{name_or_path}.yaml"
    if shipped.is_file():
        return shipped
    raise ScenarioError(
        f"unknown scenario '{name_or_path}': not a file, and not one of {', '.join(available_scenarios())}"
    )


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Read and validate a scenario; raises ScenarioError('<file>: field '<x.y>': <reason>')."""
    path = resolve_path(name_or_path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ScenarioError(f"{path}:{where} invalid YAML: {getattr(e, 'problem', e)}") from None
    if not isinstance(data, dict):
        raise ScenarioError(
            f"{path}: expected a mapping of fields at the top level, got {type(data).__name__}"
        )
    data.setdefault("name", path.stem)
    try:
        return Scenario.model_validate(data)
    except ValidationError as e:
        lines = []
        for err in e.errors():
            msg = err["msg"].removeprefix("Value error, ")
            lines.append(f"{path}: field '{_format_loc(err['loc'])}': {msg}")
        raise ScenarioError("\n".join(lines)) from None
