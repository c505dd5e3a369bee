"""The critic and the update at the end of a run: explained variance, gradient norms, Spinning Up's cost.

    python benchmarks/results/session29-selection/critic_probe.py RUN/latest.pt

Collects 2,000 robot-steps (after 2,000 of burn-in) twice in the run's own training worlds with the
checkpoint's policy (`RolloutWorker`, seed 12345): batch A and a held-out batch B. Prints
1. the explained variance of the GAE returns by the run's critic on A and on B;
2. the same after fitting a copy of the critic on A three ways: ours (4 passes of 500-sample minibatches),
   Spinning Up's default (80 full-batch passes, `train_v_iters=80`) and 20 full-batch passes; on B it says
   whether more fitting of one batch predicts the next one better;
3. the policy and value gradient norms of four 500-sample minibatches of A (the update clips each at
   `max_grad_norm`, 0.5);
4. the time of our update of A (4 x 4 minibatches, both networks) and of one full-batch pass of each
   network, hence Spinning Up's cost per epoch (80 value passes + up to 80 policy passes).
bf16 autocast and Adam at the config's learning rates throughout; 2 threads.
"""

from __future__ import annotations

import copy
import sys
import time

import numpy as np
import torch

from lognav.policy.checkpoint import read_checkpoint
from lognav.policy.networks import MAP_METHODS
from lognav.sensing import from_codes
from lognav.train.config import TrainConfig
from lognav.train.gae import explained_variance
from lognav.train.ppo import ppo_losses, ppo_update
from lognav.train.rollout import RolloutWorker, make_model


def collect(worker, model) -> dict:
    """2,000 robot-steps as the trainer's batch: map frames come back as uint8 codes (`Trainer._batch`)."""
    p = worker.collect({k: v.clone() for k, v in model.state_dict().items()}, 2000)
    b = {k: torch.as_tensor(p[k]) for k in ("goal", "act", "logp", "adv", "ret")}
    b["frames"] = torch.as_tensor(from_codes(p["frames"]) if model.method in MAP_METHODS else p["frames"])
    return b


def ev(critic, b) -> float:
    with torch.no_grad(), torch.autocast("cpu", dtype=torch.bfloat16):
        v = critic(b["frames"], b["goal"]).float().squeeze(-1)
    return explained_variance(b["ret"], v)


def fit(critic, b, passes: int, minibatch: int, lr: float, clip: float) -> float:
    """Fit `critic` to b's returns in place; returns the seconds it took."""
    opt = torch.optim.Adam(critic.parameters(), lr)
    rng = np.random.default_rng(0)
    n = b["ret"].shape[0]
    t = time.perf_counter()
    for _ in range(passes):
        perm = torch.as_tensor(rng.permutation(n))
        for s in range(0, n, minibatch):
            i = perm[s : s + minibatch]
            with torch.autocast("cpu", dtype=torch.bfloat16):
                v = critic(b["frames"][i], b["goal"][i]).float().squeeze(-1)
            loss = 0.5 * (v - b["ret"][i]).pow(2).mean()
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(critic.parameters(), clip)
            opt.step()
    return time.perf_counter() - t


def full_pass_seconds(net, b, reps: int = 3) -> float:
    t = time.perf_counter()
    for _ in range(reps):
        with torch.autocast("cpu", dtype=torch.bfloat16):
            out = net(b["frames"], b["goal"])
        out.float().pow(2).mean().backward()
    return (time.perf_counter() - t) / reps


def main() -> None:
    torch.set_num_threads(2)
    rec = read_checkpoint(sys.argv[1])
    cfg = TrainConfig(**rec["config"])
    model = make_model(cfg.model_dump())
    model.load_state_dict(rec["model"])
    worlds = [w.scenario for w in cfg.scenarios for _ in range(w.worlds)]
    worker = RolloutWorker(cfg.model_dump(), 0, worlds, 12345)
    collect(worker, model)  # burn-in: the worlds are mid-episode from here on
    a, b = collect(worker, model), collect(worker, model)
    print(f"{sys.argv[1]} (epoch {rec['epoch']}): return variance {float(a['ret'].var()):.3f}")
    print(
        f"1. the run's critic: explained variance {ev(model.critic, a):.3f} on A, {ev(model.critic, b):.3f} on B"
    )
    for name, passes, mb in (
        ("ours, 4 x 500-sample minibatches", 4, 500),
        ("Spinning Up, 80 full-batch", 80, 2000),
        ("20 full-batch", 20, 2000),
    ):
        c = copy.deepcopy(model.critic)
        s = fit(c, a, passes, mb, cfg.lr_value, cfg.max_grad_norm)
        print(f"2. fitted on A, {name}: {ev(c, a):.3f} on A, {ev(c, b):.3f} on held-out B ({s:.1f} s)")
    adv = a["adv"]
    perm = torch.as_tensor(np.random.default_rng(0).permutation(adv.shape[0]))
    for k in range(4):
        i = perm[500 * k : 500 * (k + 1)]
        ad = (adv[i] - adv[i].mean()) / (adv[i].std() + 1e-8)
        pg, v_loss, *_ = ppo_losses(
            model, a["frames"][i], a["goal"][i], a["act"][i], a["logp"][i], ad, a["ret"][i], cfg.clip, True
        )
        model.zero_grad()
        pg.backward()
        gp = float(torch.nn.utils.clip_grad_norm_(model.policy_parameters(), float("inf")))
        model.zero_grad()
        v_loss.backward()
        gv = float(torch.nn.utils.clip_grad_norm_(model.value_parameters(), float("inf")))
        print(
            f"3. minibatch {k}: policy gradient norm {gp:.2f}, value {gv:.2f} (clipped at {cfg.max_grad_norm})"
        )
    ours_cfg = cfg.model_copy(update={"target_kl": None})
    pi = torch.optim.Adam(model.policy_parameters(), cfg.lr_policy)
    vo = torch.optim.Adam(model.value_parameters(), cfg.lr_value)
    t = time.perf_counter()
    ppo_update(model, pi, vo, a, ours_cfg, np.random.default_rng(0))
    ours = time.perf_counter() - t
    ta, tc = full_pass_seconds(model.actor, a), full_pass_seconds(model.critic, a)
    print(
        f"4. our update {ours:.2f} s; one full-batch pass: actor {ta:.3f} s, critic {tc:.3f} s; Spinning Up "
        f"(80 value passes + 20 to 80 policy passes) {80 * tc + 20 * ta:.1f}-{80 * (tc + ta):.1f} s, "
        f"{(80 * tc + 20 * ta) / ours:.0f}-{80 * (tc + ta) / ours:.0f} x ours"
    )


if __name__ == "__main__":
    main()
