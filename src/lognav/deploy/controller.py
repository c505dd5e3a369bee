"""A framework-free controller for a real robot: one lidar scan + the goal -> (v, w).

`Controller(path)` runs an exported policy (``lognav export``) with ONNX Runtime only - no torch:

    ctl = Controller("policy.onnx")
    ctl.reset()                                   # at every new goal / after the robot was stopped
    v, w = ctl.act(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_max,
                   (goal_x, goal_y), range_min=scan.range_min)   # goal in the robot frame, metres

`act` resamples the scan to the policy's 180 degrees / 960 beams / 6 m (`lognav.deploy.scan`: any field of
view, beam count and sweep direction; inf / NaN / 0 readings), encodes it with the policy's method, pushes it
on the frame history (``n_frames``, 3, ``frame_stride`` calls apart, so `act` must be called once per control
period ``dt``; after `reset` the first frame fills the history, as at an episode start in training; a policy
with ``goal_frames`` > 1 stacks its goal vectors the same way), and returns the command within [0, v_max] x
[-w_max, w_max]. Within ``goal_tolerance`` (0.3 m, the training value, from the policy's metadata) of the goal
it returns (0, 0) - the robot has arrived - and keeps returning (0, 0) until `reset` (latched: a robot that
drifts 1 cm out of the circle does not start again).

Call `act` once per control period of the policy's training (``dt`` = 0.1 s, metadata): the history
holds frames 0.1 s apart as in training. With a lidar slower than 10 Hz pass its latest scan again on
the ticks where none is new (the history then keeps the right time spacing); with a faster one, use
the newest.

The same `act` interface has two scripted implementations, for tests and as references that need no
trained policy: `GoalSeekController` (turn to the goal and drive, blind to obstacles) and
`ReactiveController` (steers to the free direction closest to the goal, from the same resampled scan).
`make_controller(spec)` builds any of the three from ``"goal-seek"``, ``"reactive"`` or an ``.onnx``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from lognav.deploy.errors import DeployError
from lognav.deploy.onnx_policy import OnnxPolicy
from lognav.deploy.scan import resample
from lognav.sim.constants import BEAM_ANGLES, GOAL_TOLERANCE, MAX_RANGE, ROBOT_RADIUS, V_MAX, W_MAX
from lognav.sim.guard import guard_command


class ScanController:
    """Common part: input checks, resampling, the goal stop. Subclasses implement ``_command``."""

    name = "scan-controller"
    guard = False
    """True: every command passes `lognav.sim.guard.guard_commands` with the goal (reach cap, collision
    check on the resampled scan); `make_controller(..., guard=True)`. `lognav ros-node` guards on its own
    (after its clamps), so its controller leaves this off."""
    v_max = V_MAX
    w_max = W_MAX
    dt = 0.1

    def __init__(self, goal_tolerance: float | None = None):
        self.goal_tolerance = float(GOAL_TOLERANCE if goal_tolerance is None else goal_tolerance)
        self.arrived = False
        self.coverage = 1.0
        self.last_scan: np.ndarray | None = None
        self.steps = 0

    def reset(self) -> None:
        """Start a new episode: clear the history and the arrived latch (call at every new goal)."""
        self.arrived = False
        self.steps = 0

    def act(
        self,
        ranges,
        angle_min: float,
        angle_increment: float,
        range_max: float,
        goal_xy_robot_frame,
        range_min: float = 0.0,
    ) -> tuple[float, float]:
        """One control step: a scan (LaserScan fields) and the goal (x ahead, y left, metres, robot frame)
        -> ``(v, w)`` floats (m/s, rad/s) within the limits; (0, 0) once within ``goal_tolerance``."""
        scan = resample(ranges, angle_min, angle_increment, range_max, range_min)
        g = np.asarray(goal_xy_robot_frame, dtype=np.float64).reshape(-1)
        if g.shape != (2,) or not np.isfinite(g).all():
            raise DeployError(f"goal must be finite (x, y) in the robot frame, got {goal_xy_robot_frame!r}")
        self.last_scan = scan
        self.steps += 1
        if self.arrived or math.hypot(g[0], g[1]) <= self.goal_tolerance:
            self.arrived = True
            self._observe(scan, g)
            return 0.0, 0.0
        v, w = self._command(scan, g)
        v = float(min(max(v, 0.0), self.v_max))
        w = float(min(max(w, -self.w_max), self.w_max))
        if not (math.isfinite(v) and math.isfinite(w)):  # pragma: no cover - a broken policy file
            return 0.0, 0.0
        if self.guard:
            v = guard_command(scan, v, w, g)
        return v, w

    def _observe(self, scan: np.ndarray, goal: np.ndarray) -> None:
        """Keep the history current on steps where no command is computed (arrived)."""

    def _command(self, scan: np.ndarray, goal: np.ndarray) -> tuple[float, float]:
        raise NotImplementedError


class Controller(ScanController):
    """An exported policy (``.onnx`` path, or an `OnnxPolicy`) behind the scan + goal interface.

    ``threads``: ONNX Runtime threads (1, one core). ``goal_tolerance``: arrival radius (default: the
    policy's metadata, 0.3 m). Attributes after `act`: ``last_scan`` (the resampled ``(960,)`` scan),
    ``last_frames`` (the ``(n_frames, *frame_shape)`` history fed to the network), ``last_goal`` (the
    ``(3 * goal_frames,)`` goal input fed with it), ``arrived``.
    """

    def __init__(self, path, goal_tolerance: float | None = None, threads: int = 1):
        self.policy = path if isinstance(path, OnnxPolicy) else OnnxPolicy(path, threads=threads)
        super().__init__(self.policy.goal_tolerance if goal_tolerance is None else goal_tolerance)
        from lognav.sensing import ENCODERS, FrameStack

        pol = self.policy
        if pol.method not in ENCODERS:
            raise DeployError(f"{pol.source}: unknown observation method {pol.method!r}")
        self.encoder = ENCODERS[pol.method]
        if tuple(self.encoder.frame_shape) != tuple(pol.frame_shape):
            raise DeployError(
                f"{pol.source}: frames {pol.frame_shape} do not match the {pol.method} encoder "
                f"({self.encoder.frame_shape})"
            )
        self.name = Path(pol.source).stem
        self.method = pol.method
        self.n_frames = pol.n_frames
        self.v_max, self.w_max, self.dt = pol.v_max, pol.w_max, pol.dt
        self.frame_stride = pol.frame_stride
        self.goal_frames = pol.goal_frames
        self._stack = FrameStack(pol.n_frames, stride=pol.frame_stride)
        self._goal_stack = FrameStack(pol.goal_frames, stride=pol.frame_stride)
        self._fresh = True
        self.last_frames: np.ndarray | None = None
        self.last_goal: np.ndarray | None = None

    def reset(self) -> None:
        super().reset()
        self._fresh = True

    def _push(self, scan: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Push one step: frames ``(1, n_frames, *frame_shape)`` and goal ``(1, 3 * goal_frames)``."""
        frame = self.encoder.encode(scan[None, :])
        g = np.array([[goal[0], goal[1], math.atan2(goal[1], goal[0])]], np.float32)
        if self._fresh:
            self._fresh = False
            frames, goals = self._stack.reset(frame), self._goal_stack.reset(g)
        else:
            frames, goals = self._stack.push(frame), self._goal_stack.push(g)
        self.last_frames, self.last_goal = frames[0], goals[0].reshape(-1)
        return frames, goals.reshape(1, -1)

    def _observe(self, scan, goal) -> None:
        self._push(scan, goal)

    def _command(self, scan, goal):
        frames, goals = self._push(scan, goal)
        v, w = self.policy.run(frames, goals)[0]
        return float(v), float(w)


class GoalSeekController(ScanController):
    """`lognav.sim.goal_seek` behind the scan interface: turns to the goal and drives; ignores the scan."""

    name = "goal-seek"

    def _command(self, scan, goal):
        from lognav.sim.controllers import goal_seek

        v, w = goal_seek(np.zeros((1, 3)), goal[None, :])[0]
        return float(v), float(w)


class ReactiveController(ScanController):
    """A scripted obstacle-avoiding reference on the same resampled 180-degree scan (no learning).

    Every beam return is a point; a direction ``phi`` is free for a distance ``d`` when the robot's disc
    inflated by ``margin`` can slide ``d`` along it without touching a point. The controller picks, among
    candidate directions every ``resolution`` rad across the field of view, the one closest to the goal
    bearing that is free for ``lookahead`` m (or to the goal, if nearer), falling back to the freest
    direction; it turns towards it (w = ``k_w`` * phi) and drives at a speed that falls with the heading
    error and with the free distance straight ahead (stopping ``stop_distance`` m before an obstacle).
    With the goal behind, it turns on the spot. It has local minima (a U-shaped trap) - a floor for the
    learned policies on simple scenes, and the driver of the end-to-end ROS test.
    """

    name = "reactive"

    def __init__(
        self,
        goal_tolerance: float | None = None,
        radius: float = ROBOT_RADIUS,
        margin: float = 0.13,
        lookahead: float = 1.2,
        resolution: float = math.radians(2.0),
        k_w: float = 2.0,
        stop_distance: float = 0.12,
        slow_distance: float = 0.6,
    ):
        super().__init__(goal_tolerance)
        self.clear = radius + margin
        self.lookahead = lookahead
        self.k_w = k_w
        self.stop_distance = stop_distance
        self.slow_distance = slow_distance
        self.candidates = np.arange(-math.pi / 2, math.pi / 2 + 1e-9, resolution)
        self._cc, self._cs = np.cos(self.candidates)[:, None], np.sin(self.candidates)[:, None]

    def free_distance(self, scan: np.ndarray, directions=None) -> np.ndarray:
        """``(C,)`` distance the inflated disc can travel along each direction before touching a return."""
        hit = scan < MAX_RANGE
        r, b = scan[hit].astype(np.float64), BEAM_ANGLES[hit]
        if directions is None:
            cc, cs = self._cc, self._cs
        else:
            d = np.asarray(directions, dtype=np.float64)[:, None]
            cc, cs = np.cos(d), np.sin(d)
        out_len = cc.shape[0]
        if r.size == 0:
            return np.full(out_len, MAX_RANGE)
        px, py = r * np.cos(b), r * np.sin(b)
        along = cc * px + cs * py  # (C, P)
        lateral = np.abs(-cs * px + cc * py)
        blocked = (lateral < self.clear) & (along > 0.0)
        reach = along - np.sqrt(np.maximum(self.clear**2 - lateral**2, 0.0))
        reach = np.where(blocked, np.maximum(reach, 0.0), MAX_RANGE)
        return reach.min(axis=1)

    def _command(self, scan, goal):
        bearing = math.atan2(goal[1], goal[0])
        dist = math.hypot(goal[0], goal[1])
        if abs(bearing) > math.radians(100):  # goal behind: turn on the spot towards it
            return 0.0, math.copysign(self.w_max, bearing)
        free = self.free_distance(scan)
        need = min(self.lookahead, max(dist - self.goal_tolerance, 0.05))
        ok = free >= need
        if ok.any():
            cost = np.abs(self.candidates - bearing)
            cost[~ok] = np.inf
            phi = float(self.candidates[int(np.argmin(cost))])
        else:
            phi = float(self.candidates[int(np.argmax(free))])
        ahead = float(self.free_distance(scan, [0.0])[0])
        w = self.k_w * phi
        v = self.v_max * max(0.0, math.cos(phi)) ** 2
        v *= min(1.0, max(0.0, (ahead - self.stop_distance) / self.slow_distance))
        v *= min(1.0, dist / 0.6 + 0.2)  # slow into the goal circle
        return v, w


def make_controller(
    spec: str | Path, goal_tolerance: float | None = None, threads: int = 1, guard: bool = False
) -> ScanController:
    """``"goal-seek"``, ``"reactive"`` or the path of an exported ``.onnx`` policy -> a controller;
    ``guard=True`` passes its commands through the safety guard (`ScanController.guard`)."""
    s = str(spec)
    if s in ("goal-seek", "goal_seek", "goalseek"):
        ctl: ScanController = GoalSeekController(goal_tolerance)
    elif s == "reactive":
        ctl = ReactiveController(goal_tolerance)
    else:
        p = Path(s)
        if p.suffix.lower() == ".pt":
            raise DeployError(
                f"{p}: a torch checkpoint; the robot side runs ONNX - export it first: "
                f"lognav export --policy {p} --out {p.with_suffix('.onnx')}"
            )
        ctl = Controller(p, goal_tolerance=goal_tolerance, threads=threads)
    ctl.guard = guard
    return ctl
