"""Cost of one PPO update pass by map conv widths, side by side in one run (the session-3 width choice).

One pass = 2000 samples of (3, 48, 48) maps in minibatches of 500 through both networks (actor + critic):
forward, a surrogate loss, backward, two Adam steps - what `update_epochs` multiplies. Random inputs (the
cost does not depend on the values). Prints seconds per pass and the ratio to the first widths.

    .venv/bin/python benchmarks/update_cost.py [--threads 2] [--repeats 3] [--fp32]
"""

from __future__ import annotations

import argparse
import time

import torch

from lognav.policy.networks import ActorCritic

WIDTHS = [(16, 32, 64), (8, 16, 32)]


def pass_seconds(channels, bf16: bool, n: int = 2000, minibatch: int = 500, repeats: int = 3) -> float:
    """Median seconds of one update pass over `n` samples (after one warm-up pass)."""
    torch.manual_seed(0)
    model = ActorCritic("logmap", (48, 48), 3, channels)
    pi_opt = torch.optim.Adam(model.policy_parameters(), 3e-4)
    v_opt = torch.optim.Adam(model.value_parameters(), 1e-3)
    frames = (torch.rand(n, 3, 48, 48) > 0.5).float()
    goal, act, ret = torch.randn(n, 3), torch.randn(n, 2), torch.randn(n)

    def one_pass():
        for s in range(0, n, minibatch):
            mb = slice(s, s + minibatch)
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
                mean = model.actor(frames[mb], goal[mb])
                value = model.value(frames[mb], goal[mb])
            dist = torch.distributions.Normal(mean.float(), model.log_std.exp())
            loss = -dist.log_prob(act[mb]).sum(-1).mean() + 0.5 * (value.float() - ret[mb]).pow(2).mean()
            pi_opt.zero_grad()
            v_opt.zero_grad()
            loss.backward()
            pi_opt.step()
            v_opt.step()

    one_pass()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        one_pass()
        times.append(time.perf_counter() - t0)
    return sorted(times)[len(times) // 2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--fp32", action="store_true", help="no bf16 autocast (the shipped configs use bf16)")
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


if __name__ == "__main__":
    main()
