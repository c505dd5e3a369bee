"""Imitation warm start (config `pretrain`): behaviour cloning of the privileged ORCA expert before PPO.

Why: on 2 CPU cores PPO from a random policy plateaus far below the paper within a session's budget (README,
docs/decisions.md). Initialising a learned navigation policy from ORCA demonstrations is the standard remedy
of the crowd-navigation literature (CADRL, Chen et al. 2017; SARL, Chen et al. 2019, which imitate ORCA
and then run RL). It is a *shared training choice*: every method gets the same demonstrations (encoded
for its own observation), so the comparison stays fair. The policy still sees only its own lidar; ORCA's
privilege (true positions and velocities of all robots) is used only to label the data.

Data (`collect_demonstrations`): the run's training scenarios (the final curriculum stage), fresh episodes
without respawn, ORCA (`lognav.baselines.OrcaController`) drives every robot. The command executed is
ORCA's plus Gaussian noise (`noise`, std of v in m/s and of w in rad/s; DART, Laskey et al. 2017) so that
the data covers states next to the expert's path; the label is ORCA's clean command. Robots that do not
arrive (ORCA stalls behind walls and deadlocks in dense crowds, see `lognav.baselines.orca`) are dropped
with `keep: arrived`, so the clone does not learn to freeze.

Targets: the actor's mean regresses (MSE) to the raw action of ORCA's command (`from_command`, in [-1, 1]^2);
the critic regresses to the discounted return of the paper's reward (times `reward_scale`) along each kept
robot's demonstration, ending at its arrival. The log-std is left as initialised.
"""

from __future__ import annotations

import time

import numpy as np
import torch
from torch import nn
from tqdm import tqdm

from lognav.envs.reward import GoalDistance, paper_reward
from lognav.policy.actions import from_command
from lognav.sensing import ENCODERS, ObservationBuilder, from_codes, to_codes
from lognav.sim import World
from lognav.sim.constants import V_MAX, W_MAX


def collect_demonstrations(
    method: str,
    n_frames: int,
    scenarios: list[str],
    n_samples: int,
    *,
    noise: tuple[float, float] = (0.1, 0.3),
    keep: str = "arrived",
    gamma: float = 0.99,
    reward_scale: float = 0.01,
    seed: int = 0,
    progress: bool = True,
    frame_stride: int = 1,
    progress_distance: str = "euclidean",
    goal_frames: int = 1,
    world_options: dict | None = None,
) -> dict:
    """ORCA demonstrations encoded for `method`, until at least `n_samples` kept robot-steps.

    Episodes cycle over `scenarios` (names or YAML paths), episode j with seed `seed * 100003 + j`.
    Returns ``frames`` `(M, n_frames, *frame)` (uint8 codes for map methods, float16 ranges otherwise),
    ``goal`` `(M, 3 * goal_frames)` float32, ``act`` `(M, 2)` float32 raw targets, ``ret`` `(M,)` float32
    scaled returns, and ``stats`` (episodes, robot-episodes, arrived, kept samples, wall seconds).
    ``frame_stride``: steps between the stacked frames, as in training; ``progress_distance``: the reward's
    goal distance, as in training (`lognav.envs.reward.GoalDistance`); ``goal_frames``: goal vectors stacked,
    as in training.
    """
    from lognav.baselines import OrcaController

    if keep not in ("arrived", "all"):
        raise ValueError(f"keep must be 'arrived' or 'all', got {keep!r}")
    if not scenarios:
        raise ValueError("collect_demonstrations needs at least one scenario")
    t0 = time.perf_counter()
    rng = np.random.default_rng([seed, 7])
    sigma = np.array(noise, dtype=np.float64)
    as_codes = ENCODERS[method].stores_codes  # uint8 map codes, else float16 frames
    expert = OrcaController()
    chunks: dict[str, list] = {"frames": [], "goal": [], "act": [], "ret": []}
    kept = episodes = robot_eps = arrived_total = 0
    worlds, goal_distance = {}, {}
    bar = tqdm(total=n_samples, desc="ORCA demonstrations", unit="sample", disable=not progress, leave=False)
    while kept < n_samples:
        name = scenarios[episodes % len(scenarios)]
        if name not in worlds:
            worlds[name] = World.from_scenario(name, seed=None, respawn=False, **(world_options or {}))
            goal_distance[name] = GoalDistance(progress_distance)
        w = worlds[name]
        w.reset(seed * 100003 + episodes)
        expert.reset(w)
        builder = ObservationBuilder(method, w.n, n_frames, frame_stride, goal_frames)
        obs = builder.reset(w.scans, w.poses, w.goals)
        per_robot: list[list] = [[] for _ in range(w.n)]  # (frames, goal, raw act, reward) per step
        while not w.done:
            cmd = expert.act(w)
            act_raw = np.clip(from_command(cmd), -1.0, 1.0)
            noisy = cmd + rng.normal(size=cmd.shape) * sigma
            noisy[:, 0] = np.clip(noisy[:, 0], 0.0, V_MAX)
            noisy[:, 1] = np.clip(noisy[:, 1], -W_MAX, W_MAX)
            idx = np.flatnonzero(w.active)
            frames = obs["frames"][idx]
            frames = to_codes(frames) if as_codes else frames.astype(np.float16)
            prev = goal_distance[name](w)
            w.step(noisy)
            rew = paper_reward(prev, goal_distance[name](w), w.arrived, w.collided) * reward_scale
            for j, i in enumerate(idx):
                per_robot[i].append((frames[j], obs["goal"][i], act_raw[i], rew[i]))
            obs = builder(w.scans, w.poses, w.goals)
        episodes += 1
        robot_eps += w.n
        arrived_total += int((w.arrived & ~w.collided).sum())
        for i in range(w.n):
            if keep == "arrived" and not (w.arrived[i] and not w.collided[i]):
                continue
            steps = per_robot[i]
            if not steps:
                continue
            rewards = np.array([s[3] for s in steps], dtype=np.float64)
            ret = np.zeros_like(rewards)
            g = 0.0
            for t in range(len(rewards) - 1, -1, -1):
                g = rewards[t] + gamma * g
                ret[t] = g
            chunks["frames"].append(np.stack([s[0] for s in steps]))
            chunks["goal"].append(np.stack([s[1] for s in steps]).astype(np.float32))
            chunks["act"].append(np.stack([s[2] for s in steps]).astype(np.float32))
            chunks["ret"].append(ret.astype(np.float32))
            kept += len(steps)
            bar.update(len(steps))
        if episodes > 50 and kept == 0:
            raise RuntimeError(
                f"ORCA demonstrations: no robot arrived in {episodes} episodes of {', '.join(scenarios)}; "
                "use keep: all or other scenarios"
            )
    bar.close()
    out = {k: np.concatenate(v) for k, v in chunks.items()}
    out["stats"] = {
        "episodes": episodes,
        "robot_episodes": robot_eps,
        "arrived": arrived_total,
        "samples": int(out["act"].shape[0]),
        "wall_s": time.perf_counter() - t0,
    }
    return out


def demo_minibatch(demos: dict, idx: np.ndarray, device) -> dict[str, torch.Tensor]:
    """Rows `idx` of `collect_demonstrations` output as float32 tensors on `device`: frames (map codes
    decoded), goal `(B, 3)`, act `(B, 2)` raw targets, ret `(B,)` scaled returns."""
    f = demos["frames"][idx]
    f = from_codes(f) if f.dtype == np.uint8 else f.astype(np.float32)
    out = {"frames": torch.as_tensor(f)}
    out.update({k: torch.as_tensor(demos[k][idx]) for k in ("goal", "act", "ret")})
    return {k: v.to(device) for k, v in out.items()}


def cloning_loss(model, frames, goal, target, bf16: bool = False) -> torch.Tensor:
    """Behaviour-cloning loss: the batch mean of the actor mean's squared error (summed over v, w) to the
    raw targets `(B, 2)`; the networks run under bfloat16 autocast with `bf16`, the loss in float32."""
    with torch.autocast(frames.device.type, dtype=torch.bfloat16, enabled=bf16):
        mean = model.actor(frames, goal)
    return (mean.float() - target).pow(2).sum(-1).mean()


def pretrain(
    model,
    demos: dict,
    *,
    epochs: int,
    minibatch_size: int = 500,
    lr_policy: float = 3e-4,
    lr_value: float = 1e-3,
    max_grad_norm: float = 0.5,
    bf16: bool = False,
    seed: int = 0,
    progress: bool = True,
) -> list[dict]:
    """Behaviour cloning of the actor's mean (MSE to the raw targets) and value regression, `epochs` passes.

    `model` is an `ActorCritic` (any device; the demos are moved minibatch by minibatch). Returns one
    `{"epoch", "bc_loss", "v_loss", "wall_s"}` per pass. Raises FloatingPointError on a non-finite loss.
    """
    device = next(model.parameters()).device
    n = int(demos["act"].shape[0])
    pi_opt = torch.optim.Adam(model.actor.parameters(), lr=lr_policy)
    v_opt = torch.optim.Adam(model.critic.parameters(), lr=lr_value)
    rng = np.random.default_rng([seed, 11])
    rows = []
    t0 = time.perf_counter()
    model.train()
    bar = tqdm(total=epochs, desc="behaviour cloning", unit="pass", disable=not progress, leave=False)
    for ep in range(epochs):
        bc_losses, v_losses = [], []
        perm = rng.permutation(n)
        for s in range(0, n, minibatch_size):
            mb = demo_minibatch(demos, perm[s : s + minibatch_size], device)
            bc = cloning_loss(model, mb["frames"], mb["goal"], mb["act"], bf16)
            with torch.autocast(device.type, dtype=torch.bfloat16, enabled=bf16):
                value = model.value(mb["frames"], mb["goal"])
            v_loss = 0.5 * (value.float() - mb["ret"]).pow(2).mean()
            if not torch.isfinite(bc + v_loss):
                raise FloatingPointError(
                    f"behaviour cloning: non-finite loss (bc {bc.item():.4g}, value {v_loss.item():.4g})"
                )
            pi_opt.zero_grad(set_to_none=True)
            v_opt.zero_grad(set_to_none=True)
            (bc + v_loss).backward()
            nn.utils.clip_grad_norm_(model.actor.parameters(), max_grad_norm)
            nn.utils.clip_grad_norm_(model.critic.parameters(), max_grad_norm)
            pi_opt.step()
            v_opt.step()
            bc_losses.append(bc.item())
            v_losses.append(v_loss.item())
        rows.append(
            {
                "epoch": ep + 1,
                "bc_loss": float(np.mean(bc_losses)),
                "v_loss": float(np.mean(v_losses)),
                "wall_s": time.perf_counter() - t0,
            }
        )
        bar.update(1)
        bar.set_postfix(bc=f"{rows[-1]['bc_loss']:.4f}", v=f"{rows[-1]['v_loss']:.3f}")
    bar.close()
    model.eval()
    return rows
