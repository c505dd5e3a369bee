"""ONNX export of a policy network (the deterministic command), with everything a run time needs in its
metadata, checked against torch.

`export_onnx(checkpoint_or_model, out)` writes an ONNX graph whose output ``command`` is (v, w) directly:
the policy network's mean followed by the action mapping of `lognav.policy.actions` (clip, then scale),
so a robot needs no lognav code to turn the output into a command; ``raw_mean`` (the mean before the
mapping) is a second output. The graph has a dynamic batch axis.

The exporter: torch's TorchScript-based exporter (``dynamo=False``). torch 2.13's default exporter
(``dynamo=True``, torch.export) needs the ``onnxscript`` package, which lognav does not depend on; the
TorchScript exporter handles these plain conv/linear graphs exactly (outputs match torch to ~1e-7).
This module imports torch; the run-time side (`OnnxPolicy`, `Controller`) does not.
"""

from __future__ import annotations

import io
import json
import math
import os
import warnings
from pathlib import Path

import numpy as np

from lognav.deploy.errors import DeployError
from lognav.deploy.onnx_policy import FORMAT, OnnxPolicy
from lognav.sensing import ENCODERS

OPSET = 17
TOLERANCE = 1e-5
"""Largest |ONNX - torch| accepted on the command and the raw mean (the issue's bound)."""


def _wrapper(model):
    import torch

    from lognav.sim.constants import V_MAX, W_MAX

    class CommandHead(torch.nn.Module):
        """actor(frames, goal) -> (command (v, w), raw_mean), the mapping of `lognav.policy.to_command`."""

        def __init__(self, actor):
            super().__init__()
            self.actor = actor

        def forward(self, frames, goal):
            raw = self.actor(frames, goal)
            a = torch.clamp(raw, -1.0, 1.0)
            v = V_MAX * (a[:, 0:1] + 1.0) / 2.0
            w = W_MAX * a[:, 1:2]
            return torch.cat([v, w], dim=1), raw

    return CommandHead(model.actor).eval()


def torch_command(model, frames: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The reference: (`to_command(actor(frames, goal))`, raw mean) computed by torch, float32."""
    import torch

    from lognav.policy.actions import to_command

    with torch.no_grad():
        raw = model.actor(torch.as_tensor(frames), torch.as_tensor(goal)).numpy()
    return to_command(raw), raw


def _metadata(model, source: str, extra: dict | None) -> dict[str, str]:
    import torch

    from lognav.sensing import MAP_SIZE, N_RINGS, N_SECTORS
    from lognav.sensing._conventions import BLOCK
    from lognav.sim.constants import (
        BEAM_ANGLES,
        DT,
        FOV,
        GOAL_TOLERANCE,
        MAX_RANGE,
        N_BEAMS,
        ROBOT_RADIUS,
        V_MAX,
        W_MAX,
    )

    encoder = {
        "n_beams": N_BEAMS,
        "angle_min": float(BEAM_ANGLES[0]),
        "angle_max": float(BEAM_ANGLES[-1]),
        "angle_increment": float(BEAM_ANGLES[1] - BEAM_ANGLES[0]),
        "fov": float(FOV),
        "max_range": MAX_RANGE,
        "miss_reads": MAX_RANGE,
        "beam_order": "beam 0 at angle_min (the robot's right), counter-clockwise; 0 rad = heading",
        "sectors": N_SECTORS,
        "beams_per_sector": BLOCK,
        "downsample": "minimum of every 20 beams",
        "rings": N_RINGS,
        "ring_bounds": "[f(g k), f(g (k+1))), f(x) = exp(x) - 1, g = ln(max_range + 1) / rings",
        "map_size": MAP_SIZE,
        "map_values": {"free": 0.0, "obstacle": 1.0, "unknown": 0.5},
        "frames_order": "oldest first; at an episode start the stack holds the first frame repeated",
    }
    action = {
        "v_max": V_MAX,
        "w_max": W_MAX,
        "mapping": "v = v_max * (clip(a0, -1, 1) + 1) / 2; w = w_max * clip(a1, -1, 1)",
        "outputs": {"command": "(B, 2) float32 (v m/s, w rad/s), mapping applied", "raw_mean": "(B, 2) a"},
        "mapping_in_graph": True,
        "log_std": [float(x) for x in model.log_std.detach().cpu().numpy()],
        "stochastic": "a = raw_mean + exp(log_std) * N(0, 1), then the mapping (what training sampled)",
    }
    goal = {
        "inputs": "(B, 3) float32: x ahead (m), y left (m) of the goal in the robot frame, atan2(y, x) (rad)",
        "scale_in_graph": "x / 5, y / 5, bearing / pi (applied inside the network)",
    }
    if model.goal_frames > 1:  # absent from the metadata when 1 (every shipped model), so those exports stay
        goal["inputs"] = (
            f"(B, {3 * model.goal_frames}) float32: {model.goal_frames} stacked (x ahead m, y left m, "
            "atan2(y, x) rad) of the goal in the robot frame of their step, frame_stride steps apart, oldest first"
        )
    meta = {
        "lognav_format": FORMAT,
        "method": model.method,
        "frame_shape": json.dumps([int(s) for s in model.frame_shape]),
        "n_frames": str(int(model.n_frames)),
        "frame_stride": str(int(model.frame_stride)),
        **({"goal_frames": str(int(model.goal_frames))} if model.goal_frames > 1 else {}),
        "channels": json.dumps([int(c) for c in model.channels]),
        "encoder": json.dumps(encoder),
        "action": json.dumps(action),
        "goal_features": json.dumps(goal),
        "dt": str(DT),
        "goal_tolerance": str(GOAL_TOLERANCE),
        "robot_radius": str(ROBOT_RADIUS),
        "source": json.dumps({"checkpoint": source, **(extra or {})}),
        "torch_version": torch.__version__,
    }
    return meta


def _load_model(policy):
    """A checkpoint path (`lognav.policy.checkpoint.load_model`) or an ActorCritic -> (model, source,
    extra metadata)."""
    from lognav.policy.checkpoint import load_model
    from lognav.policy.networks import ActorCritic

    if isinstance(policy, ActorCritic):
        return policy.eval(), "(in-memory model)", {}
    p = Path(policy)
    model, rec = load_model(p)
    extra = {k: rec[k] for k in ("epoch",) if isinstance(rec.get(k), int | float)}
    return model, str(p), extra


def export_onnx(policy, out: str | Path, *, verify: bool = True, seed: int = 0) -> dict:
    """Export ``policy`` (a ``.pt`` checkpoint path or an `ActorCritic`) to ``out`` (atomically).

    Returns ``{"path", "method", "n_frames", "frame_shape", "max_abs_diff_command",
    "max_abs_diff_raw", "bytes"}``; with ``verify`` (default) the file is reloaded with ONNX Runtime
    and compared with torch on random observations (batch 1 and 16); a difference above `TOLERANCE`
    raises `DeployError` and removes nothing but the temporary file.
    """
    import onnx
    import torch

    model, source, extra = _load_model(policy)
    if model.std_mode != "parameter":
        raise DeployError(
            f"{source or 'this policy'}: std_mode '{model.std_mode}' (a per-state log-std, session 37 trial) is not "
            "exported: the ONNX file carries one log-std in its metadata; export a 'parameter' model"
        )
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    head = _wrapper(model)
    frames = torch.zeros((1, model.n_frames, *model.frame_shape), dtype=torch.float32)
    goal = torch.zeros((1, 3 * model.goal_frames), dtype=torch.float32)
    buf = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript exporter's deprecation notice
        torch.onnx.export(
            head,
            (frames, goal),
            buf,
            dynamo=False,
            input_names=["frames", "goal"],
            output_names=["command", "raw_mean"],
            dynamic_axes={k: {0: "batch"} for k in ("frames", "goal", "command", "raw_mean")},
            opset_version=OPSET,
        )
    proto = onnx.load_from_string(buf.getvalue())
    onnx.checker.check_model(proto)
    proto.producer_name = "lognav"
    proto.doc_string = (
        f"lognav {model.method} policy: frames (B, {model.n_frames}, "
        f"{', '.join(map(str, model.frame_shape))}) + goal (B, {3 * model.goal_frames}) -> command (B, 2) = (v, w)"
    )
    del proto.metadata_props[:]
    for k, v in _metadata(model, source, extra).items():
        entry = proto.metadata_props.add()
        entry.key, entry.value = k, v
    tmp = out.with_name(f".{out.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "wb") as f:
            f.write(proto.SerializeToString())
            f.flush()
            os.fsync(f.fileno())
        result = {
            "path": str(out),
            "method": model.method,
            "n_frames": int(model.n_frames),
            "frame_shape": [int(s) for s in model.frame_shape],
            "bytes": tmp.stat().st_size,
        }
        if verify:
            result.update(verify_onnx(model, tmp, seed=seed))
            worst = max(result["max_abs_diff_command"], result["max_abs_diff_raw"])
            if not worst <= TOLERANCE:
                raise DeployError(
                    f"{out}: the ONNX graph differs from torch by {worst:.3g} (> {TOLERANCE}); not written"
                )
        os.replace(tmp, out)
    finally:
        if tmp.exists():
            tmp.unlink()
    return result


def random_observations(model, batch: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Observations spanning what the encoders produce: map values {0, 0.5, 1} for the coded maps,
    [0, 1] for the range methods, `logmaplinear` and `logmappaper`; goals within 8 m in any direction."""
    shape = (batch, model.n_frames, *model.frame_shape)
    if ENCODERS[model.method].stores_codes:
        frames = rng.choice(np.array([0.0, 0.5, 1.0], np.float32), size=shape)
    else:
        frames = rng.random(shape, dtype=np.float32)
    xy = rng.uniform(-8.0, 8.0, (batch * model.goal_frames, 2))
    goal = np.column_stack([xy, np.arctan2(xy[:, 1], xy[:, 0])]).astype(np.float32)
    return frames.astype(np.float32), goal.reshape(batch, 3 * model.goal_frames)


def verify_onnx(model, path: str | Path, seed: int = 0, batches=(1, 16)) -> dict:
    """Max |ONNX Runtime - torch| over random observations, on the command and on the raw mean."""
    pol = OnnxPolicy(path)
    rng = np.random.default_rng(seed)
    dc = dr = 0.0
    for b in batches:
        frames, goal = random_observations(model, b, rng)
        cmd, raw = pol.run_raw(frames, goal)
        ref_cmd, ref_raw = torch_command(model, frames, goal)
        dc = max(dc, float(np.abs(cmd - ref_cmd).max()))
        dr = max(dr, float(np.abs(raw - ref_raw).max()))
    return {
        "max_abs_diff_command": dc if math.isfinite(dc) else float("inf"),
        "max_abs_diff_raw": dr if math.isfinite(dr) else float("inf"),
    }
