"""Policy and value networks of the paper (section III-C) for the four observation methods.

Map methods (logmap, gridmap): input `(B, 3, 48, 48)` (3 stacked frames as channels). Three conv layers,
kernel 3, stride 1, ReLU, each followed by a 2x2 max-pool (48 -> 23 -> 10 -> 4), FC 512, concatenate the
goal features, FC 512, then the head (2 action means, or 1 value). The pool is applied before the ReLU,
which computes the same function (ReLU is monotone) with a quarter of the ReLU work; weights are stored
in channels_last order at run time (same numbers, faster CPU kernels). Channel widths are a config choice;
(16, 32, 64) is the default (about 4x cheaper on CPU than (32, 64, 128), DESIGN section 6).
Range methods (sensor: `(B, 3, 960)`, angular: `(B, 3, 48)`): Fan et al.'s trunk, Conv1d(32, k5, s2) ->
Conv1d(32, k3, s2) -> FC 256 -> concatenate goal -> FC 128 -> head.
The goal features (x, y in m, bearing in rad) are scaled by `GOAL_SCALE` before the concatenation.
`mean_squash="tanh"` (session 27 trial) ends the actor with a tanh, so the raw action mean stays inside the
clip box (-1, 1)^2: after `to_command` that is v = 0.6 sigmoid(2 z) and w = 0.9 tanh(z), the bounded means
of Long et al. 2018 / Fan et al. 2020 (sigmoid for v, tanh for w). "none" (the default, every shipped
model) leaves the mean unbounded.
"""

from __future__ import annotations

import torch
from torch import nn

MEAN_SQUASHES = ("none", "tanh")
MAP_METHODS = ("logmap", "logpolar", "logmap360", "logmapmax", "logmaplinear", "gridmap")
RANGE_METHODS = ("sensor", "angular")
METHODS = MAP_METHODS + RANGE_METHODS
GOAL_SCALE = torch.tensor([1 / 5.0, 1 / 5.0, 1 / 3.14159265])


def _conv_out(size: int, layers: int) -> int:
    for _ in range(layers):
        size = (size - 2) // 2  # conv k3 s1 (no padding) then 2x2 max-pool
    return size


class MapNet(nn.Module):
    """Conv trunk on `(B, k, 48, 48)` maps + goal `(B, 3)` -> `(B, out_dim)`."""

    def __init__(
        self,
        out_dim: int,
        n_frames: int = 3,
        size: int = 48,
        channels=(16, 32, 64),
        hidden: int = 512,
        out_tanh: bool = False,
    ):
        super().__init__()
        self.out_tanh = bool(out_tanh)  # tanh on the head's output (no weights)
        layers, c_in = [], n_frames
        for c in channels:
            # max-pool before ReLU: the same function (ReLU is monotone), ReLU on 4x fewer values
            layers += [nn.Conv2d(c_in, c, 3, 1), nn.MaxPool2d(2), nn.ReLU()]
            c_in = c
        self.conv = nn.Sequential(*layers, nn.Flatten())
        flat = c_in * _conv_out(size, len(channels)) ** 2
        self.fc1 = nn.Sequential(nn.Linear(flat, hidden), nn.ReLU())
        self.fc2 = nn.Sequential(nn.Linear(hidden + 3, hidden), nn.ReLU())
        self.head = nn.Linear(hidden, out_dim)

    def forward(self, frames: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
        # channels_last: the conv and pool kernels run 2x faster on CPU (measured, DESIGN section 7)
        h = self.fc1(self.conv(frames.contiguous(memory_format=torch.channels_last)))
        out = self.head(self.fc2(torch.cat([h, goal * GOAL_SCALE.to(goal.device)], dim=1)))
        return torch.tanh(out) if self.out_tanh else out


class RangeNet(nn.Module):
    """1D conv trunk on `(B, k, L)` ranges + goal `(B, 3)` -> `(B, out_dim)` (Fan et al. 2020)."""

    def __init__(
        self, out_dim: int, n_frames: int = 3, length: int = 960, hidden=(256, 128), out_tanh: bool = False
    ):
        super().__init__()
        self.out_tanh = bool(out_tanh)  # tanh on the head's output (no weights)
        self.conv = nn.Sequential(
            nn.Conv1d(n_frames, 32, 5, 2), nn.ReLU(), nn.Conv1d(32, 32, 3, 2), nn.ReLU(), nn.Flatten()
        )
        with torch.no_grad():
            flat = self.conv(torch.zeros(1, n_frames, length)).shape[1]
        self.fc1 = nn.Sequential(nn.Linear(flat, hidden[0]), nn.ReLU())
        self.fc2 = nn.Sequential(nn.Linear(hidden[0] + 3, hidden[1]), nn.ReLU())
        self.head = nn.Linear(hidden[1], out_dim)

    def forward(self, frames: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
        h = self.fc1(self.conv(frames))
        out = self.head(self.fc2(torch.cat([h, goal * GOAL_SCALE.to(goal.device)], dim=1)))
        return torch.tanh(out) if self.out_tanh else out


def make_net(
    method: str, out_dim: int, frame_shape: tuple[int, ...], n_frames: int, channels, out_tanh: bool = False
) -> nn.Module:
    if method in MAP_METHODS:
        return MapNet(out_dim, n_frames, frame_shape[-1], tuple(channels), out_tanh=out_tanh)
    if method in RANGE_METHODS:
        return RangeNet(out_dim, n_frames, frame_shape[-1], out_tanh=out_tanh)
    raise ValueError(f"unknown method '{method}': choose one of {', '.join(METHODS)}")


class ActorCritic(nn.Module):
    """Separate policy and value networks of the same shape, and a standalone learned log-std `(2,)`.

    The policy outputs the mean of a Gaussian over a raw action `a` in R^2; `to_command` maps it to
    (v, w) (see `lognav.policy.actions`). Log-probabilities are those of the raw `a`, which is what PPO
    stores, so the ratio is exact whatever the mapping does. `mean_squash="tanh"` bounds that mean to
    (-1, 1)^2 (module docstring); the default "none" leaves it unbounded.
    """

    def __init__(
        self,
        method: str,
        frame_shape,
        n_frames: int = 3,
        channels=(16, 32, 64),
        log_std_init=-0.5,
        frame_stride: int = 1,
        mean_squash: str = "none",
    ):
        super().__init__()
        if mean_squash not in MEAN_SQUASHES:
            raise ValueError(f"unknown mean_squash '{mean_squash}': choose one of {', '.join(MEAN_SQUASHES)}")
        self.mean_squash = mean_squash
        self.method = method
        self.frame_shape = tuple(frame_shape)
        self.n_frames = n_frames
        self.frame_stride = int(frame_stride)  # steps between the stacked frames (not a weight)
        self.channels = tuple(channels)
        self.actor = make_net(method, 2, self.frame_shape, n_frames, channels, out_tanh=mean_squash == "tanh")
        self.critic = make_net(method, 1, self.frame_shape, n_frames, channels)
        self.log_std = nn.Parameter(torch.full((2,), float(log_std_init)))
        nn.init.orthogonal_(self.actor.head.weight, 0.01)
        nn.init.zeros_(self.actor.head.bias)
        nn.init.orthogonal_(self.critic.head.weight, 1.0)
        nn.init.zeros_(self.critic.head.bias)
        if method in MAP_METHODS:
            self.to(memory_format=torch.channels_last)

    def dist(self, frames, goal) -> torch.distributions.Normal:
        mean = self.actor(frames, goal)
        return torch.distributions.Normal(mean, self.log_std.exp().expand_as(mean))

    def value(self, frames, goal) -> torch.Tensor:
        if self.critic is None:
            raise RuntimeError(
                "this network came from a policy-only checkpoint (a shipped model): it has no value network; "
                "resume training from the run's latest.pt"
            )
        return self.critic(frames, goal).squeeze(-1)

    def drop_critic(self) -> ActorCritic:
        """Remove the value network (inference only: the shipped models carry the policy alone)."""
        self.critic = None
        return self

    def policy_parameters(self):
        return list(self.actor.parameters()) + [self.log_std]

    def value_parameters(self):
        return [] if self.critic is None else list(self.critic.parameters())
