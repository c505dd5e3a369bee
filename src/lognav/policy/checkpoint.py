"""Checkpoint files: atomic writes, validated loads, and the `Policy` object evaluation and deployment use.

A checkpoint is a `torch.save` of a plain dict (loadable with `weights_only=True`):
  format "lognav-policy-v1", method, frame_shape, n_frames, channels, model (state_dict), and for
  training checkpoints also config (dict), epoch, optimizers, rng, stats.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import torch

from lognav.errors import LognavError
from lognav.policy.actions import to_command
from lognav.policy.networks import METHODS, ActorCritic

FORMAT = "lognav-policy-v1"


class CheckpointError(LognavError, ValueError):
    """A checkpoint that is missing or unusable; the message names the path and the problem."""


def atomic_torch_save(obj, path: str | Path) -> Path:
    """`torch.save` to a temporary file beside `path`, fsync, then rename over it (never a torn file)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "wb") as f:
        torch.save(obj, f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    return path


def model_record(model: ActorCritic) -> dict:
    return {
        "format": FORMAT,
        "method": model.method,
        "frame_shape": list(model.frame_shape),
        "n_frames": model.n_frames,
        "frame_stride": model.frame_stride,
        "goal_frames": model.goal_frames,
        "channels": list(model.channels),
        "mean_squash": model.mean_squash,
        "std_mode": model.std_mode,
        "model": model.state_dict(),
    }


def architecture(record: dict) -> dict:
    """The `ActorCritic` keyword arguments of a checkpoint record (method, frame_shape, n_frames, channels,
    frame_stride, mean_squash, std_mode, goal_frames; checkpoints before session 8 have no frame_stride: 1,
    before session 27 no mean_squash: "none", before session 37 no std_mode: "parameter", before session 42
    no goal_frames: 1)."""
    return {
        "method": record["method"],
        "frame_shape": tuple(record["frame_shape"]),
        "n_frames": record["n_frames"],
        "channels": tuple(record["channels"]),
        "frame_stride": int(record.get("frame_stride", 1)),
        "mean_squash": str(record.get("mean_squash", "none")),
        "std_mode": str(record.get("std_mode", "parameter")),
        "goal_frames": int(record.get("goal_frames", 1)),
    }


def build_model(record: dict) -> ActorCritic:
    """The network of a checkpoint record; `parts: "actor"` (a shipped model) gives one without a critic."""
    model = ActorCritic(**architecture(record))
    if record.get("parts") == "actor":
        model.drop_critic()
    model.load_state_dict(record["model"])
    return model


def policy_record(record: dict) -> dict:
    """A checkpoint record reduced to what inference needs: the policy network and log-std, no critic,
    no optimizer state (`parts: "actor"`); other keys are kept. About half the size of the weights."""
    rec = {k: v for k, v in record.items() if k != "optimizers"}
    rec["model"] = {k: v for k, v in record["model"].items() if not k.startswith("critic.")}
    rec["parts"] = "actor"
    return rec


def read_checkpoint(path: str | Path) -> dict:
    """Load and validate a checkpoint dict; raises CheckpointError naming the path and the problem."""
    p = Path(path)
    if not p.is_file():
        raise CheckpointError(f"{p}: checkpoint not found")
    try:
        rec = torch.load(p, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises many kinds on truncated or foreign files
        raise CheckpointError(
            f"{p}: not a readable checkpoint ({type(e).__name__}: {str(e)[:200]})"
        ) from None
    if not isinstance(rec, dict) or rec.get("format") != FORMAT:
        raise CheckpointError(f"{p}: not a lognav checkpoint (expected format '{FORMAT}')")
    missing = [k for k in ("method", "frame_shape", "n_frames", "channels", "model") if k not in rec]
    if missing:
        raise CheckpointError(f"{p}: checkpoint lacks {', '.join(missing)}")
    if rec["method"] not in METHODS:
        raise CheckpointError(f"{p}: unknown method '{rec['method']}'")
    return rec


class Policy:
    """A trained policy for inference: `act(obs) -> (N, 2)` float32 (v, w) commands within the limits.

    obs: `{"frames": (N, n_frames, *frame_shape) float32, "goal": (N, 3 * goal_frames) float32}` as built by
    `lognav.sensing.ObservationBuilder(policy.method, N, policy.n_frames, policy.frame_stride,
    policy.goal_frames)`.
    """

    def __init__(self, model: ActorCritic, source: str = ""):
        self.model = model.eval()
        self.method = model.method
        self.n_frames = model.n_frames
        self.frame_stride = model.frame_stride
        self.goal_frames = model.goal_frames
        self.frame_shape = model.frame_shape
        self.source = source

    @torch.no_grad()
    def act(
        self, obs: dict, deterministic: bool = True, rng: np.random.Generator | None = None
    ) -> np.ndarray:
        frames = torch.as_tensor(np.asarray(obs["frames"], dtype=np.float32))
        goal = torch.as_tensor(np.asarray(obs["goal"], dtype=np.float32))
        if frames.shape[0] == 0:
            return np.zeros((0, 2), np.float32)
        if deterministic:
            return to_command(self.model.actor(frames, goal).numpy())
        mean, log_std = self.model.mean_log_std(frames, goal)
        rng = rng or np.random.default_rng()
        noise = rng.standard_normal(tuple(mean.shape)).astype(np.float32)
        return to_command(mean.numpy() + noise * log_std.exp().numpy())


def load_model(path: str | Path) -> tuple[ActorCritic, dict]:
    """The network of a `.pt` checkpoint (CPU, eval mode) and the checkpoint's record."""
    p = Path(path)
    if p.suffix.lower() == ".onnx":
        raise CheckpointError(
            f"{p}: an ONNX file; this needs a .pt checkpoint (ONNX: lognav.deploy.load_onnx_policy)"
        )
    rec = read_checkpoint(p)
    try:
        model = build_model(rec)
    except Exception as e:
        raise CheckpointError(
            f"{p}: weights do not fit the network ({type(e).__name__}: {str(e)[:200]})"
        ) from None
    return model.eval(), rec


def load_policy(path: str | Path) -> Policy:
    """The policy of a `.pt` checkpoint (training or shipped), on the CPU, in eval mode."""
    return Policy(load_model(path)[0], str(path))


def average_checkpoints(paths: list[str | Path]) -> dict:
    """The uniform average of the policy weights (and log-std) of checkpoints of one architecture.

    Averaging the checkpoints of one run's last tests (stochastic weight averaging, Izmailov et al. 2018)
    smooths the epoch-to-epoch swings of PPO fine-tuning. Returns an actor-only record (`policy_record`)
    with the last checkpoint's other keys and `averaged_from`: `[{"path", "epoch"}]`. Raises
    CheckpointError naming the first checkpoint whose architecture or weight shapes differ.
    """
    if not paths:
        raise CheckpointError("average_checkpoints: no checkpoints given")
    recs = [policy_record(read_checkpoint(p)) for p in paths]
    first = recs[0]
    want = architecture(first)

    def shapes(rec: dict) -> dict:
        return {k: tuple(v.shape) for k, v in rec["model"].items()}

    for p, rec in zip(paths[1:], recs[1:], strict=True):
        got = architecture(rec)
        for k in want:
            if got[k] != want[k]:
                raise CheckpointError(f"{p}: {k} {got[k]} differs from {paths[0]}'s {want[k]}")
        if shapes(rec) != shapes(first):
            raise CheckpointError(f"{p}: weights differ in names or shapes from {paths[0]}'s")
    out = dict(recs[-1])
    out["model"] = {
        k: torch.stack([r["model"][k].float() for r in recs]).mean(0).to(first["model"][k].dtype)
        for k in first["model"]
    }
    out["averaged_from"] = [
        {"path": str(p), "epoch": r.get("epoch")} for p, r in zip(paths, recs, strict=True)
    ]
    return out
