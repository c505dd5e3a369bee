"""The PPO update (clipped surrogate, value regression), two optimizers as in Table I."""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from lognav.policy.networks import ActorCritic
from lognav.train.imitation import cloning_loss, demo_minibatch


class NonFiniteLossError(FloatingPointError):
    """A loss became NaN or inf; the update is abandoned before any parameter changes."""


def bound_loss(mean: torch.Tensor) -> torch.Tensor:
    """`sum((|mean| - 1)+^2)` over the action dims, averaged over the rows of `mean` `(B, 2)` (raw units).

    Zero inside the command box [-1, 1]^2 (`lognav.policy.actions`); outside it, a pull back to the box.
    """
    return torch.relu(mean.abs() - 1.0).pow(2).sum(-1).mean()


def ppo_losses(model: ActorCritic, frames, goal, act, old_logp, adv, ret, clip: float, bf16: bool = False):
    """Per-minibatch losses: (policy loss, value loss, entropy, approx KL, clip fraction, ratio, bound loss).

    bf16: run the networks under bfloat16 autocast (on the device the frames are on); log-probs, ratios and
    losses stay float32.
    """
    with torch.autocast(frames.device.type, dtype=torch.bfloat16, enabled=bf16):
        mean, log_std = model.mean_log_std(frames, goal)
        value = model.value(frames, goal)
    mean, value = mean.float(), value.float()
    dist = torch.distributions.Normal(mean, log_std.exp().expand_as(mean))
    logp = dist.log_prob(act).sum(-1)
    log_ratio = logp - old_logp
    ratio = log_ratio.exp()
    pg = -torch.min(ratio * adv, ratio.clamp(1 - clip, 1 + clip) * adv).mean()
    v_loss = 0.5 * (value - ret).pow(2).mean()
    ent = dist.entropy().sum(-1).mean()
    with torch.no_grad():
        kl = ((ratio - 1) - log_ratio).mean()
        clipfrac = ((ratio - 1).abs() > clip).float().mean()
    return pg, v_loss, ent, kl, clipfrac, ratio, bound_loss(mean)


def ppo_update(
    model,
    pi_opt,
    v_opt,
    batch: dict,
    cfg,
    rng: np.random.Generator,
    update_policy: bool = True,
    demos: dict | None = None,
    bc_weight: float = 0.0,
) -> dict:
    """`update_epochs` passes of minibatch SGD over `batch` (tensors); returns mean statistics.

    update_policy: False leaves the policy (network and log-std) as it is and fits the value network only
    (the critic warm-up after an imitation warm start).
    demos, bc_weight: with a weight > 0, every minibatch adds `bc_weight` times the cloning loss of
    `minibatch_size` demonstration rows drawn from `rng` (config `pretrain.bc_coef`).
    Statistics: means of pi_loss, v_loss, entropy, kl, clipfrac, bound (the bound loss, logged whatever
    `bound_coef`), and bc_loss (NaN without the cloning term).
    Raises NonFiniteLossError (before stepping) if a loss is not finite.
    """
    n = batch["act"].shape[0]
    stats = {"pi_loss": [], "v_loss": [], "entropy": [], "kl": [], "clipfrac": [], "bc_loss": [], "bound": []}
    cloning = update_policy and demos is not None and bc_weight > 0.0
    for _ in range(cfg.update_epochs):
        perm = torch.as_tensor(rng.permutation(n)).to(batch["act"].device)
        kls = []
        for s in range(0, n, cfg.minibatch_size):
            mb = perm[s : s + cfg.minibatch_size]
            adv = batch["adv"][mb]
            if cfg.norm_adv and adv.numel() > 1:
                adv = (adv - adv.mean()) / (adv.std() + 1e-8)
            pg, v_loss, ent, kl, clipfrac, _, bound = ppo_losses(
                model,
                batch["frames"][mb],
                batch["goal"][mb],
                batch["act"][mb],
                batch["logp"][mb],
                adv,
                batch["ret"][mb],
                cfg.clip,
                cfg.bf16,
            )
            loss = pg - cfg.ent_coef * ent + cfg.bound_coef * bound + v_loss if update_policy else v_loss
            bc = torch.zeros(())
            if cloning:
                idx = rng.integers(demos["act"].shape[0], size=cfg.minibatch_size)
                demo = demo_minibatch(demos, idx, batch["act"].device)
                bc = cloning_loss(model, demo["frames"], demo["goal"], demo["act"], cfg.bf16)
                loss = loss + bc_weight * bc
            if not torch.isfinite(loss):
                raise NonFiniteLossError(
                    f"non-finite loss (policy {pg.item():.4g}, value {v_loss.item():.4g}, entropy {ent.item():.4g}, "
                    f"cloning {bc.item():.4g})"
                )
            pi_opt.zero_grad(set_to_none=True)
            v_opt.zero_grad(set_to_none=True)
            loss.backward()
            nn.utils.clip_grad_norm_(model.policy_parameters(), cfg.max_grad_norm)
            nn.utils.clip_grad_norm_(model.value_parameters(), cfg.max_grad_norm)
            if update_policy:
                pi_opt.step()
            v_opt.step()
            measured = {
                "pi_loss": pg,
                "v_loss": v_loss,
                "entropy": ent,
                "kl": kl,
                "clipfrac": clipfrac,
                "bound": bound,
            }
            if cloning:
                measured["bc_loss"] = bc
            for k, v in measured.items():
                stats[k].append(v.item())
            kls.append(float(kl))
        if cfg.target_kl is not None and np.mean(kls) > cfg.target_kl:
            break
    return {k: float(np.mean(v)) if v else float("nan") for k, v in stats.items()}
