"""Run an exported policy with ONNX Runtime only (no torch): `OnnxPolicy` and `load_onnx_policy`.

The ONNX graph (written by `lognav.deploy.export.export_onnx`) has inputs ``frames``
``(B, n_frames, *frame_shape)`` float32 and ``goal`` ``(B, 3)`` float32 (goal x, y in metres in the
robot frame, x ahead, y left, and its bearing atan2(y, x) in rad), and outputs ``command`` ``(B, 2)``
float32 = (v m/s, w rad/s), the deterministic command (the action mapping of `lognav.policy.actions`
is inside the graph: v = v_max (clip(a0, -1, 1) + 1) / 2, w = w_max clip(a1, -1, 1)), and
``raw_mean`` ``(B, 2)``, the Gaussian mean before the mapping. Its metadata (`metadata_props`, string
values, JSON where structured) says everything a run time needs; `METADATA_KEYS` lists them.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from lognav.deploy.errors import PolicyFileError

FORMAT = "lognav-onnx-v1"
"""Value of the ``lognav_format`` metadata key of every export."""

METADATA_KEYS = (
    "lognav_format",  # FORMAT
    "method",  # observation method: logmap, gridmap, sensor, angular
    "frame_shape",  # JSON list, one frame's shape, e.g. [48, 48]
    "n_frames",  # frames stacked (3), oldest first
    "frame_stride",  # control steps between stacked frames (1: consecutive; absent before session 8)
    "goal_frames",  # goal vectors stacked in the goal input (present only when > 1; absent: 1)
    "channels",  # JSON list, conv widths of the map networks
    "encoder",  # JSON: lidar convention and encoder parameters (beams, bearings, max range, rings...)
    "action",  # JSON: v_max, w_max, the mapping, the output names
    "goal_features",  # JSON: definition and scale of the goal input
    "dt",  # control period the policy was trained with (s): one frame per dt
    "goal_tolerance",  # arrival radius of training (m)
    "robot_radius",  # m
    "source",  # the checkpoint exported (path), its epoch when known
)


def _session_options(threads: int):
    import onnxruntime as ort

    so = ort.SessionOptions()
    so.intra_op_num_threads = max(1, int(threads))
    so.inter_op_num_threads = 1
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    # one-thread inference at batch 1: no spinning worker threads to steal the robot's other cores
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    return so


class OnnxPolicy:
    """An exported policy on ONNX Runtime (CPU): the same interface as `lognav.policy.Policy`.

    ``act(obs, deterministic=True) -> (N, 2)`` float32 (v, w) from
    ``obs = {"frames": (N, n_frames, *frame_shape), "goal": (N, 3)}`` (as built by
    `lognav.sensing.ObservationBuilder`). ``deterministic=False`` samples the raw action around the
    exported mean with the log-std stored in the metadata, then maps it, as `Policy.act` does.
    Attributes: ``method``, ``n_frames``, ``frame_shape``, ``metadata`` (the parsed metadata dict),
    ``v_max``, ``w_max``, ``dt``, ``goal_tolerance``, ``source`` (path).
    ``threads``: ONNX Runtime intra-op threads (1: batch-1 inference is fastest on one core).
    """

    def __init__(self, path: str | Path, threads: int = 1):
        p = Path(path)
        self.source = str(p)
        if not p.is_file():
            raise PolicyFileError(f"{p}: ONNX policy not found")
        try:
            import onnxruntime as ort
        except ImportError as e:  # pragma: no cover - a dependency of lognav
            raise PolicyFileError(f"{p}: onnxruntime is not installed ({e})") from None
        try:
            self.session = ort.InferenceSession(
                str(p), _session_options(threads), providers=["CPUExecutionProvider"]
            )
        except Exception as e:  # ORT raises its own exception types for foreign or truncated files
            raise PolicyFileError(
                f"{p}: not a readable ONNX model ({type(e).__name__}: {str(e)[:200]})"
            ) from None
        meta = dict(self.session.get_modelmeta().custom_metadata_map)
        if meta.get("lognav_format") != FORMAT:
            raise PolicyFileError(
                f"{p}: not a lognav policy export (metadata lognav_format is "
                f"{meta.get('lognav_format')!r}, expected {FORMAT!r}; export one with `lognav export`)"
            )
        try:
            self.metadata = _parse_metadata(meta)
        except (KeyError, ValueError, TypeError) as e:
            raise PolicyFileError(f"{p}: bad lognav metadata ({type(e).__name__}: {e})") from None
        m = self.metadata
        self.method: str = m["method"]
        self.frame_shape: tuple[int, ...] = tuple(m["frame_shape"])
        self.n_frames: int = int(m["n_frames"])
        self.frame_stride: int = int(m.get("frame_stride", 1))  # exports before session 8: consecutive
        self.goal_frames: int = int(m.get("goal_frames", 1))  # goal input (B, 3 * goal_frames)
        self.v_max = float(m["action"]["v_max"])
        self.w_max = float(m["action"]["w_max"])
        self.dt = float(m.get("dt", 0.1))
        self.goal_tolerance = float(m.get("goal_tolerance", 0.3))
        names_in = [i.name for i in self.session.get_inputs()]
        names_out = [o.name for o in self.session.get_outputs()]
        if names_in != ["frames", "goal"] or "command" not in names_out:
            raise PolicyFileError(
                f"{p}: unexpected graph signature: inputs {names_in}, outputs {names_out} "
                "(expected inputs frames, goal and an output command)"
            )
        shape = self.session.get_inputs()[0].shape
        if list(shape[1:]) != [self.n_frames, *self.frame_shape]:
            raise PolicyFileError(
                f"{p}: input frames has shape {shape}, metadata says (B, {self.n_frames}, "
                f"{', '.join(map(str, self.frame_shape))})"
            )
        gshape = self.session.get_inputs()[1].shape
        if list(gshape[1:]) != [3 * self.goal_frames]:
            raise PolicyFileError(
                f"{p}: input goal has shape {gshape}, metadata says (B, {3 * self.goal_frames}) "
                f"({self.goal_frames} stacked goal vectors)"
            )
        self._out = ["command"]
        self._out_raw = ["command", "raw_mean"] if "raw_mean" in names_out else ["command"]

    def run(self, frames: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """``(B, n_frames, *frame_shape)`` float32 frames and ``(B, 3 * goal_frames)`` goal -> ``(B, 2)``
        (v, w)."""
        return self.session.run(
            self._out,
            {
                "frames": np.ascontiguousarray(frames, dtype=np.float32),
                "goal": np.ascontiguousarray(goal, dtype=np.float32),
            },
        )[0]

    def run_raw(self, frames: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Both outputs: ``(command, raw_mean)``, each ``(B, 2)`` float32."""
        out = self.session.run(
            self._out_raw,
            {
                "frames": np.ascontiguousarray(frames, dtype=np.float32),
                "goal": np.ascontiguousarray(goal, dtype=np.float32),
            },
        )
        return out[0], out[-1]

    def act(
        self, obs: dict, deterministic: bool = True, rng: np.random.Generator | None = None
    ) -> np.ndarray:
        frames = np.asarray(obs["frames"], dtype=np.float32)
        if frames.shape[0] == 0:
            return np.zeros((0, 2), np.float32)
        if deterministic:
            return self.run(frames, obs["goal"])
        log_std = self.metadata["action"].get("log_std")
        if log_std is None or "raw_mean" not in self._out_raw:
            raise ValueError(f"{self.source}: this export holds no log-std; evaluate it deterministically")
        _, raw = self.run_raw(frames, obs["goal"])
        rng = rng or np.random.default_rng()
        raw = raw + rng.standard_normal(raw.shape).astype(np.float32) * np.exp(np.float32(log_std))
        return self.command(raw)

    def command(self, raw: np.ndarray) -> np.ndarray:
        """The action mapping of the graph, in NumPy: raw ``(N, 2)`` -> (v, w) ``(N, 2)`` float32."""
        a = np.clip(np.asarray(raw, dtype=np.float32), -1.0, 1.0)
        return np.stack([self.v_max * (a[:, 0] + 1.0) / 2.0, self.w_max * a[:, 1]], axis=1).astype(np.float32)

    def __repr__(self) -> str:
        return f"OnnxPolicy({self.source!r}, method={self.method!r}, n_frames={self.n_frames})"


def _parse_metadata(meta: dict[str, str]) -> dict:
    out: dict = {}
    for key, value in meta.items():
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    for key in ("method", "frame_shape", "n_frames", "action"):
        if key not in out:
            raise KeyError(f"missing key {key!r}")
    out["method"] = str(out["method"])
    out["frame_shape"] = [int(x) for x in out["frame_shape"]]
    out["n_frames"] = int(out["n_frames"])
    for key in ("frame_stride", "goal_frames"):
        if int(out.get(key, 1)) < 1:
            raise ValueError(f"{key} must be >= 1, got {out[key]}")
    for k in ("v_max", "w_max"):
        if not math.isfinite(float(out["action"][k])):
            raise ValueError(f"action.{k} is not finite")
    return out


def load_onnx_policy(path: str | Path, threads: int = 1) -> OnnxPolicy:
    """The `OnnxPolicy` of an exported ``.onnx`` file; `PolicyFileError` names the path and the problem."""
    return OnnxPolicy(path, threads=threads)
