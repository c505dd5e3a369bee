"""Rollout workers: step several worlds with a shared policy and return GAE-ready samples.

One worker owns a few worlds (any mix of scenarios) and a CPU copy of the networks. Every iteration it
batches the observations of all active robots of all its worlds into one forward pass, steps every world,
computes the paper's reward, and records per-robot streams. Finished robots respawn (config `respawn`) or
wait until their world's episode ends and the world resets. Episodes run on across epochs.

The same class runs in-process, in a local process (`backends.LocalBackend`) or as a Ray actor.
"""

from __future__ import annotations

import pickle
import time

import numpy as np
import torch

from lognav.envs.reward import GoalDistance, paper_reward
from lognav.policy.actions import to_command
from lognav.policy.networks import ActorCritic
from lognav.sensing import ENCODERS, ObservationBuilder, to_codes
from lognav.sim import World
from lognav.train.gae import compute_gae


def make_model(cfg: dict) -> ActorCritic:
    enc = ENCODERS[cfg["method"]]
    return ActorCritic(
        cfg["method"],
        enc.frame_shape,
        cfg["n_frames"],
        cfg["channels"],
        cfg["log_std_init"],
        frame_stride=cfg["frame_stride"],
        mean_squash=cfg["mean_squash"],
        std_mode=cfg["std_mode"],
        goal_frames=cfg["goal_frames"],
    )


class RolloutWorker:
    """Collects samples from its worlds. cfg: a `TrainConfig.model_dump()`; worlds: scenario names."""

    def __init__(self, cfg: dict, worker_id: int, scenarios: list[str], seed: int):
        torch.set_num_threads(1)
        self.cfg = cfg
        self.worker_id = worker_id
        self.model = make_model(cfg)
        self.model.eval()
        self.as_codes = ENCODERS[cfg["method"]].stores_codes  # uint8 codes, else float32
        self.rng = np.random.default_rng(seed)
        torch.manual_seed(seed)
        self.set_worlds(scenarios)

    def set_worlds(self, scenarios: list[str]) -> None:
        """(Re)build this worker's worlds, e.g. when the curriculum switches stage."""
        self.scenarios = list(scenarios)
        self.worlds, self.builders, self.obs = [], [], []
        self.goal_distance = [GoalDistance(self.cfg["progress_distance"]) for _ in self.scenarios]
        for name in self.scenarios:
            w = World.from_scenario(
                name,
                seed=int(self.rng.integers(2**31)),
                respawn=self.cfg["respawn"],
                robot_margin=self.cfg["robot_margin"],
                accel_limits=self.cfg.get("accel_limits"),
            )
            b = ObservationBuilder(
                self.cfg["method"],
                w.n,
                self.cfg["n_frames"],
                self.cfg["frame_stride"],
                self.cfg["goal_frames"],
            )
            self.worlds.append(w)
            self.builders.append(b)
            self.obs.append(b.reset(w.scans, w.poses, w.goals))
        self.ep_ret = [np.zeros(w.n) for w in self.worlds]

    def get_state(self) -> bytes:
        """Everything the next `collect` depends on, pickled: the worlds mid-episode, the frame stacks, the
        running episode returns and both random streams (checkpointed so that a resumed run is exact)."""
        return pickle.dumps(
            {
                "scenarios": self.scenarios,
                "worlds": self.worlds,
                "builders": self.builders,
                "obs": self.obs,
                "ep_ret": self.ep_ret,
                "rng": self.rng.bit_generator.state,
                "torch_rng": torch.get_rng_state(),
            }
        )

    def set_state(self, blob: bytes) -> None:
        """Restore a `get_state()` (from the run's own latest.pt: it is a pickle, load only files you trust)."""
        s = pickle.loads(blob)
        self.scenarios, self.worlds, self.builders = s["scenarios"], s["worlds"], s["builders"]
        self.obs, self.ep_ret = s["obs"], s["ep_ret"]
        self.goal_distance = [GoalDistance(self.cfg["progress_distance"]) for _ in self.scenarios]
        self.rng.bit_generator.state = s["rng"]
        torch.set_rng_state(s["torch_rng"])

    def _reset_world(self, k: int) -> None:
        w = self.worlds[k]
        w.reset(int(self.rng.integers(2**31)))
        self.obs[k] = self.builders[k].reset(w.scans, w.poses, w.goals)
        self.ep_ret[k][:] = 0.0

    def _forward(self, frames: np.ndarray, goal: np.ndarray):
        f = torch.as_tensor(frames)
        g = torch.as_tensor(goal)
        dist = self.model.dist(f, g)
        a = dist.sample()
        return a.numpy(), dist.log_prob(a).sum(-1).numpy(), self.model.value(f, g).numpy()

    @torch.no_grad()
    def collect(self, state_dict: dict, n_samples: int) -> dict:
        """Run until at least `n_samples` robot transitions; return flat sample arrays and statistics."""
        self.model.load_state_dict(state_dict)
        scale = self.cfg["reward_scale"]
        gamma, lam = self.cfg["gamma"], self.cfg["lam"]
        K = len(self.worlds)
        rec = [{k: [] for k in ("rew", "val", "valid", "term", "trunc", "boot")} for _ in range(K)]
        frames, goals, acts, logps, order = [], [], [], [], []  # order: (k, t, robot indices)
        outcomes = {"arrived": 0, "collided": 0, "timeout": 0}
        returns = []
        t_sim = t_enc = t_inf = 0.0
        count = 0
        t_step = 0
        while count < n_samples:
            idx = [np.flatnonzero(w.active) for w in self.worlds]
            f = np.concatenate([self.obs[k]["frames"][idx[k]] for k in range(K)])
            g = np.concatenate([self.obs[k]["goal"][idx[k]] for k in range(K)])
            t0 = time.perf_counter()
            a, lp, v = self._forward(f, g)
            t_inf += time.perf_counter() - t0
            cmd = to_command(a)
            frames.append(to_codes(f) if self.as_codes else f)
            goals.append(g)
            acts.append(a)
            logps.append(lp)
            off = 0
            for k, w in enumerate(self.worlds):
                n_act = idx[k].size
                r = rec[k]
                valid = np.zeros(w.n, bool)
                valid[idx[k]] = True
                val = np.zeros(w.n, np.float32)
                val[idx[k]] = v[off : off + n_act]
                act = np.zeros((w.n, 2))
                act[idx[k]] = cmd[off : off + n_act]
                off += n_act
                order.append((k, t_step, idx[k]))
                t0 = time.perf_counter()
                prev = self.goal_distance[k](w)
                w.step(act)
                rew = paper_reward(prev, self.goal_distance[k](w), w.arrived, w.collided) * valid
                t_sim += time.perf_counter() - t0
                term = valid & (w.arrived | w.collided)
                trunc = valid & w.timed_out
                self.ep_ret[k] += rew
                for i in np.flatnonzero(term | trunc):
                    returns.append(self.ep_ret[k][i])
                    outcomes["arrived" if w.arrived[i] else "collided" if w.collided[i] else "timeout"] += 1
                    self.ep_ret[k][i] = 0.0
                respawned = np.zeros(w.n, bool)
                if w.respawn_enabled and term.any() and not w.done:
                    respawned[w.respawn(np.flatnonzero(term))] = True
                t0 = time.perf_counter()
                self.obs[k] = self.builders[k](w.scans, w.poses, w.goals, reset_mask=respawned)
                t_enc += time.perf_counter() - t0
                boot = np.zeros(w.n, np.float32)
                if trunc.any():
                    ti = np.flatnonzero(trunc)
                    boot[ti] = self._forward(self.obs[k]["frames"][ti], self.obs[k]["goal"][ti])[2]
                for key, arr in (
                    ("rew", rew * scale),
                    ("val", val),
                    ("valid", valid),
                    ("term", term),
                    ("trunc", trunc),
                    ("boot", boot),
                ):
                    r[key].append(arr)
                if w.done:
                    self._reset_world(k)
            count += sum(i.size for i in idx)
            t_step += 1
        # bootstrap values of the streams still going, then GAE per world
        advs, rets = [], []
        for k, w in enumerate(self.worlds):
            last = np.zeros(w.n, np.float32)
            ai = np.flatnonzero(w.active)
            if ai.size:
                last[ai] = self._forward(self.obs[k]["frames"][ai], self.obs[k]["goal"][ai])[2]
            r = {key: np.stack(vals) for key, vals in rec[k].items()}
            adv, ret = compute_gae(
                r["rew"], r["val"], r["valid"], r["term"], r["trunc"], r["boot"], last, gamma, lam
            )
            advs.append(adv)
            rets.append(ret)
        adv_flat = np.concatenate([advs[k][t, i] for k, t, i in order])
        ret_flat = np.concatenate([rets[k][t, i] for k, t, i in order])
        return {
            "frames": np.concatenate(frames),
            "goal": np.concatenate(goals),
            "act": np.concatenate(acts),
            "logp": np.concatenate(logps),
            "adv": adv_flat,
            "ret": ret_flat,
            "returns": np.asarray(returns, np.float32),
            "outcomes": outcomes,
            "times": {"sim": t_sim, "encode": t_enc, "inference": t_inf},
        }
