"""Cost of one PPO update pass by map conv widths, side by side in one run (the session-3 width choice).

One pass = the trainer's own `ppo_update` with `update_epochs: 1` over 2000 samples of (3, 48, 48) maps in
minibatches of 500: both networks forward and backward, gradient clipping, two Adam steps - what
`update_epochs` multiplies. Random inputs (the cost does not depend on the values). Prints seconds per
pass and the ratio to the first widths.

`--inference` adds what a rollout worker pays per step (session 43): one thread, no gradient, actor and critic
forward on a (12, 3, 48, 48) batch (one world of 12 robots, the walled crowd), in ms per robot-sample, for
the shipped widths, the session-3 widths and the paper's code's 64 / 128 / 256 (`DDRL4NAV`).

    .venv/bin/python benchmarks/update_cost.py [--threads 2] [--repeats 3] [--fp32] [--inference]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from lognav.policy.networks import ActorCritic
from lognav.train.config import validate_config
from lognav.train.ppo import ppo_update

WIDTHS = [(16, 32, 64), (8, 16, 32)]
INFERENCE_WIDTHS = [(8, 16, 32), (16, 32, 64), (64, 128, 256)]


def pass_seconds(channels, bf16: bool, n: int = 2000, minibatch: int = 500, repeats: int = 3) -> float:
    """Median seconds of one `ppo_update` pass over `n` samples (after one warm-up pass)."""
    torch.manual_seed(0)
    model = ActorCritic("logmap", (48, 48), 3, channels)
    pi_opt = torch.optim.Adam(model.policy_parameters(), 3e-4)
    v_opt = torch.optim.Adam(model.value_parameters(), 1e-3)
    batch = {
        "frames": (torch.rand(n, 3, 48, 48) > 0.5).float(),
        "goal": torch.randn(n, 3),
        "act": torch.randn(n, 2),
        "logp": torch.randn(n),
        "adv": torch.randn(n),
        "ret": torch.randn(n),
    }
    # the shipped configs' update choices, one pass (what `update_epochs` multiplies)
    cfg = validate_config(
        {
            "name": "update-cost",
            "method": "logmap",
            "scenarios": [{"scenario": "crowd"}],
            "update_epochs": 1,
            "minibatch_size": minibatch,
            "steps_per_epoch": n,
            "target_kl": None,
            "bf16": bf16,
        }
    )
    rng = np.random.default_rng(0)
    ppo_update(model, pi_opt, v_opt, batch, cfg, rng)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        ppo_update(model, pi_opt, v_opt, batch, cfg, rng)
        times.append(time.perf_counter() - t0)
    return sorted(times)[len(times) // 2]


def sample_ms(channels, robots: int = 12, repeats: int = 50) -> float:
    """Median ms per robot-sample of one rollout step's actor + critic forward on `robots` observations,
    on one thread as a rollout worker runs (after 5 warm-up steps)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    model = ActorCritic("logmap", (48, 48), 3, channels)
    frames = (torch.rand(robots, 3, 48, 48) > 0.5).float()
    goal = torch.randn(robots, 3)
    times = []
    with torch.no_grad():
        for i in range(repeats + 5):
            t0 = time.perf_counter()
            model.dist(frames, goal)
            model.value(frames, goal)
            if i >= 5:
                times.append(time.perf_counter() - t0)
    torch.set_num_threads(threads)
    return 1000 * sorted(times)[len(times) // 2] / robots


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--fp32", action="store_true", help="no bf16 autocast (the shipped configs use bf16)")
    ap.add_argument(
        "--inference", action="store_true", help="also a rollout worker's forward cost per sample"
    )
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.set_flush_denormal(True)
    base = None
    for ch in WIDTHS:
        s = pass_seconds(ch, not args.fp32, repeats=args.repeats)
        base = base or s
        params = sum(p.numel() for p in ActorCritic("logmap", (48, 48), 3, ch).actor.parameters())
        print(
            f"channels {ch}: {s:.3f} s per 2000-sample pass ({base / s:.2f}x), {params:,} policy parameters"
        )
    if args.inference:
        first = None
        for ch in INFERENCE_WIDTHS:
            ms = sample_ms(ch)
            first = first or ms
            print(
                f"channels {ch}: {ms:.2f} ms per robot-sample, rollout forward on 1 thread ({ms / first:.1f}x); "
                f"{2000 * ms / 1000:.0f} s of one core per 2000-sample epoch"
            )


if __name__ == "__main__":
    main()
