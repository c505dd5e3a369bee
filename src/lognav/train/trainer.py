"""DPPO training loop: collect with the workers, update the shared policy, test, log, checkpoint.

Run directory layout (everything a run needs to be understood and resumed):
  config.yaml      the full config of the run
  latest.pt        model + both optimizers + epoch + counters + the machine of every `train` call
                   (`lognav.machine`, resumes included), written atomically every epoch
  best.pt          the checkpoint with the best test reach rate so far
  tested/          epoch_NNNN.pt: the policy at every tested epoch (actor only, 2.1 MB for the map methods),
                   with its test reach (`last_reach`), for choosing or averaging (`lognav average`) later
  pretrain.csv     the imitation warm start's passes (config `pretrain` only)
  log.csv          one row per epoch (EpRet, ReachRate, losses, KL, entropy, samples/s, wall time, time split)
  tb/              TensorBoard events
Resume (`--resume RUN_DIR`) reloads latest.pt: the epoch count, the optimizers and the counters go on, and
so do the workers' worlds (mid-episode), frame stacks and random streams, and the update's random stream:
a resumed run is the uninterrupted run, bit for bit. Resuming with another worker count (or a checkpoint
without worker states) restarts the worlds from fresh episodes seeded by (seed, epoch).
"""

from __future__ import annotations

import copy
import csv
import math
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from lognav.errors import LognavError
from lognav.machine import machine_info
from lognav.policy.checkpoint import atomic_torch_save, model_record, policy_record, read_checkpoint
from lognav.sensing import from_codes
from lognav.train.backends import make_backend
from lognav.train.config import TrainConfig, save_config, validate_config
from lognav.train.gae import explained_variance
from lognav.train.ppo import NonFiniteLossError, ppo_update
from lognav.train.quick_eval import reach_rate
from lognav.train.rollout import make_model

LOG_FIELDS = [
    "epoch",
    "samples",
    "EpRet",
    "TrainReach",
    "TrainCollide",
    "TrainTimeout",
    "ReachRate",
    "episodes",
    "pi_loss",
    "v_loss",
    "entropy",
    "kl",
    "clipfrac",
    "explained_var",
    "bc_loss",
    "bound",
    "log_std_v",
    "log_std_w",
    "samples_per_s",
    "wall_time",
    "t_collect",
    "t_update",
    "t_eval",
    "t_sim",
    "t_encode",
    "t_inference",
]
# The columns that measure time: two runs of one seed on one machine differ only there.
TIMING_FIELDS = frozenset(k for k in LOG_FIELDS if k.startswith("t_") or k in ("samples_per_s", "wall_time"))


class TrainingError(LognavError, RuntimeError):
    """Training stopped (e.g. a non-finite loss); the last good checkpoint is kept."""


def assign_worlds(cfg: TrainConfig, epoch: int) -> list[list[str]]:
    """Spread the epoch's worlds over max(1, workers) workers, round-robin."""
    names = [w.scenario for w in cfg.worlds_for_epoch(epoch) for _ in range(w.worlds)]
    n = max(1, cfg.workers)
    return [names[i::n] or names[:1] for i in range(n)]


def lr_factor(cfg: TrainConfig, epoch: int) -> float:
    """The learning-rate multiplier of the update after `epoch` finished epochs (0-based): 1 unless `anneal_lr`.

    With `anneal_lr` it falls linearly, 1 for the first epoch to 1/cfg.epochs for the last; it depends on the
    epoch only, so a resumed run gets the same rates as the uninterrupted one.
    """
    if not cfg.anneal_lr:
        return 1.0
    return max(1.0 - epoch / cfg.epochs, 1.0 / cfg.epochs)


def policy_lr_factor(cfg: TrainConfig, epoch: int) -> float:
    """The policy's learning-rate multiplier after `epoch` finished epochs: `lr_factor`, times
    `lr_step_factor` from `lr_step_epoch` on (the critic's rate has no step). Depends on the epoch only."""
    step = cfg.lr_step_factor if cfg.lr_step_epoch is not None and epoch >= cfg.lr_step_epoch else 1.0
    return lr_factor(cfg, epoch) * step


def learner_device(name: str) -> torch.device:
    """The device of the PPO update; a clear error where CUDA is asked for and this torch has none."""
    if name == "cuda" and not torch.cuda.is_available():
        raise TrainingError(
            f"device: cuda, but this torch ({torch.__version__}) sees no CUDA GPU; use device: cpu or install a "
            "CUDA build of torch"
        )
    return torch.device(name)


class Trainer:
    def __init__(self, cfg: TrainConfig, run_dir: str | Path, resume: bool = False):
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.run_dir.mkdir(parents=True, exist_ok=True)
        torch.set_num_threads(cfg.threads)
        torch.manual_seed(cfg.seed)
        self.model = make_model(cfg.model_dump())
        torch.set_flush_denormal(True)
        self.device = learner_device(cfg.device)
        # self.model (CPU) is what workers, tests and checkpoints read; the update runs on self.learner,
        # the same object on CPU, a copy on the GPU (its weights are copied back after every update)
        self.learner = self.model if self.device.type == "cpu" else copy.deepcopy(self.model).to(self.device)
        self.pi_opt = torch.optim.Adam(self.learner.policy_parameters(), lr=cfg.lr_policy)
        self.v_opt = torch.optim.Adam(self.learner.value_parameters(), lr=cfg.lr_value)
        self.epoch = 0
        self.samples = 0
        self.wall = 0.0
        self.best_reach = -1.0
        self.last_reach = float("nan")
        self.pretrained: dict | None = None  # statistics of the imitation warm start, once it has run
        self.demos: dict | None = None  # ORCA's demonstrations, kept for the cloning term (pretrain.bc_coef)
        self.machines: list[dict] = []  # machine_info() of every train() call, with its from_epoch
        self._saved_workers: dict | None = None  # {"assignment", "states"} from latest.pt, until restored
        rng_state = None
        if resume:
            rng_state = self._load(self.run_dir / "latest.pt")
        # written on resume too: with overrides (e.g. more epochs) config.yaml describes the run as it goes on
        save_config(cfg, self.run_dir / "config.yaml")
        self.rng = np.random.default_rng([cfg.seed, self.epoch])
        if rng_state is not None:
            self.rng.bit_generator.state = rng_state

    @classmethod
    def resume(cls, run_dir: str | Path, **overrides) -> Trainer:
        """Continue the run in `run_dir` from its latest checkpoint (overrides: e.g. epochs, workers)."""
        import yaml

        run_dir = Path(run_dir)
        data = yaml.safe_load((run_dir / "config.yaml").read_text())
        data.update({k: v for k, v in overrides.items() if v is not None})
        return cls(validate_config(data, str(run_dir / "config.yaml")), run_dir, resume=True)

    # -- checkpoints -------------------------------------------------------------------------------
    def _record(self, workers: dict | None = None) -> dict:
        """The checkpoint; `workers` ({"assignment", "states"}) only for latest.pt (exact resume)."""
        rec = model_record(self.model)
        rec.update(
            config=self.cfg.model_dump(mode="json"),
            epoch=self.epoch,
            samples=self.samples,
            wall_time=self.wall,
            best_reach=self.best_reach,
            last_reach=self.last_reach,
            pretrained=self.pretrained,
            machines=self.machines,
            rng_state=self.rng.bit_generator.state,
            workers=workers,
            optimizers={"policy": self.pi_opt.state_dict(), "value": self.v_opt.state_dict()},
        )
        return rec

    def _load(self, path: Path) -> dict | None:
        """Restore latest.pt; returns the update's random-stream state (None in older checkpoints)."""
        rec = read_checkpoint(path)
        self.model.load_state_dict(rec["model"])
        if self.learner is not self.model:
            self.learner.load_state_dict(rec["model"])
        self.pi_opt.load_state_dict(rec["optimizers"]["policy"])
        self.v_opt.load_state_dict(rec["optimizers"]["value"])
        self.epoch, self.samples, self.wall = rec["epoch"], rec["samples"], rec["wall_time"]
        self.best_reach, self.last_reach = rec["best_reach"], rec["last_reach"]
        self.pretrained = rec.get("pretrained")
        self.machines = list(rec.get("machines") or [])
        self._saved_workers = rec.get("workers")
        return rec.get("rng_state")

    # -- imitation warm start ----------------------------------------------------------------------
    def _demonstrations(self, progress: bool) -> dict:
        """ORCA's demonstrations on the final-stage training scenarios (config `pretrain`), seeded by the run's
        seed (the same data on every call); kept in `self.demos` while the cloning term needs them."""
        from lognav.train.imitation import collect_demonstrations

        cfg, pc = self.cfg, self.cfg.pretrain
        names = list(dict.fromkeys(w.scenario for w in cfg.scenarios))
        demos = collect_demonstrations(
            cfg.method,
            cfg.n_frames,
            names,
            pc.samples,
            noise=pc.noise,
            keep=pc.keep,
            gamma=cfg.gamma,
            reward_scale=cfg.reward_scale,
            seed=cfg.seed,
            progress=progress,
            frame_stride=cfg.frame_stride,
            progress_distance=cfg.progress_distance,
            goal_frames=cfg.goal_frames,
            world_options=cfg.world_options,
        )
        if pc.bc_coef > 0.0:
            self.demos = demos
        return demos

    def _pretrain(self, progress: bool) -> None:
        """Clone ORCA on the final-stage training scenarios (config `pretrain`), then save latest.pt."""
        from lognav.train.imitation import pretrain

        cfg, pc = self.cfg, self.cfg.pretrain
        t0 = time.perf_counter()
        demos = self._demonstrations(progress)
        try:
            rows = pretrain(
                self.learner,
                demos,
                epochs=pc.epochs,
                minibatch_size=cfg.minibatch_size,
                lr_policy=cfg.lr_policy,
                lr_value=cfg.lr_value,
                max_grad_norm=cfg.max_grad_norm,
                bf16=cfg.bf16,
                seed=cfg.seed,
                progress=progress,
            )
        except FloatingPointError as e:
            raise TrainingError(f"{cfg.name}: imitation warm start: {e}; nothing was saved") from None
        if self.learner is not self.model:
            self.model.load_state_dict(self.learner.state_dict())
        with open(self.run_dir / "pretrain.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        wall = time.perf_counter() - t0
        self.wall += wall
        self.pretrained = {
            **demos["stats"],
            "passes": pc.epochs,
            "bc_loss": rows[-1]["bc_loss"],
            "total_s": wall,
        }
        atomic_torch_save(self._record(), self.run_dir / "latest.pt")

    # -- one epoch ---------------------------------------------------------------------------------
    @torch.no_grad()
    def _mean_log_std(self, batch: dict) -> list[float]:
        """(v, w) log-std: the parameter, or with std_mode "state" its mean over the epoch's first 500 samples."""
        if self.model.std_mode == "parameter":
            return self.model.log_std.tolist()
        n = min(500, int(batch["act"].shape[0]))
        _, log_std = self.learner.mean_log_std(batch["frames"][:n], batch["goal"][:n])
        return log_std.mean(0).tolist()

    def _batch(self, parts: list[dict]) -> dict:
        frames = np.concatenate([p["frames"] for p in parts])
        if frames.dtype == np.uint8:  # map codes (see RolloutWorker.as_codes)
            frames = from_codes(frames)
        b = {
            "frames": frames,
            **{k: np.concatenate([p[k] for p in parts]) for k in ("goal", "act", "logp", "adv", "ret")},
        }
        return {k: torch.as_tensor(v).to(self.device) for k, v in b.items()}

    def _log_row(self, row: dict) -> None:
        path = self.run_dir / "log.csv"
        new = not path.exists()
        fields = LOG_FIELDS
        if not new:  # a run resumed from an older version keeps its own columns
            with open(path, newline="") as f:
                fields = next(csv.reader(f), None) or LOG_FIELDS
        with open(path, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
            if new:
                w.writeheader()
            w.writerow({k: row.get(k, "") for k in LOG_FIELDS})
        if self.tb is not None:
            for k, v in row.items():
                if k != "epoch" and isinstance(v, int | float) and math.isfinite(v):
                    self.tb.add_scalar(k, v, row["epoch"])

    def train(self, epochs: int | None = None, progress: bool = True, minutes: float | None = None) -> dict:
        """Train until `epochs` (default cfg.epochs) epochs are done in total; returns the last log row.

        minutes: also stop after the epoch that passes this many minutes of wall time in this call (latest.pt
        then holds that epoch; `resume` goes on from it).
        """
        cfg = self.cfg
        target = cfg.epochs if epochs is None else epochs
        self.machines.append({**machine_info(), "from_epoch": self.epoch})
        if cfg.pretrain is not None and self.epoch == 0 and self.pretrained is None:
            self._pretrain(progress)
        if self.demos is None and any(cfg.bc_weight(e) > 0 for e in range(self.epoch, target)):
            self._demonstrations(progress)  # a resumed run: the same demonstrations again (same seed)
        deadline = None if minutes is None else time.perf_counter() + 60.0 * minutes
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.tb = SummaryWriter(str(self.run_dir / "tb"))
        except ImportError:
            self.tb = None
        n_workers = max(1, cfg.workers)
        per_worker = math.ceil(cfg.steps_per_epoch / n_workers)
        assignment = assign_worlds(cfg, self.epoch)
        saved, self._saved_workers = self._saved_workers, None
        if saved is not None and len(saved["states"]) == n_workers:
            assignment = saved["assignment"]  # the loop below switches stage where the original run did
        elif saved is not None:
            tqdm.write(
                f"{cfg.name}: latest.pt has {len(saved['states'])} worker states, this run {n_workers} workers: "
                "the worlds restart from fresh episodes (the run goes on, but not as the original would have)"
            )
            saved = None
        seeds = [
            int(s) for s in np.random.default_rng([cfg.seed, self.epoch, 1]).integers(2**31, size=n_workers)
        ]
        backend = make_backend(cfg, assignment, seeds)
        if saved is not None:
            backend.set_state(saved["states"])
        row = {}
        bar = tqdm(total=target, initial=self.epoch, desc=cfg.name, unit="epoch", disable=not progress)
        try:
            while self.epoch < target:
                t_start = time.perf_counter()
                new_assignment = assign_worlds(cfg, self.epoch)
                if new_assignment != assignment:
                    backend.set_worlds(new_assignment)
                    assignment = new_assignment
                state = {k: v.detach().clone() for k, v in self.model.state_dict().items()}
                parts = backend.collect(state, per_worker)
                t_collect = time.perf_counter() - t_start
                t0 = time.perf_counter()
                batch = self._batch(parts)
                self.learner.train()
                for opt, lr in (
                    (self.pi_opt, cfg.lr_policy * policy_lr_factor(cfg, self.epoch)),
                    (self.v_opt, cfg.lr_value * lr_factor(cfg, self.epoch)),
                ):
                    for group in opt.param_groups:
                        group["lr"] = lr
                try:
                    frozen = cfg.pretrain is not None and self.epoch < cfg.pretrain.critic_epochs
                    stats = ppo_update(
                        self.learner,
                        self.pi_opt,
                        self.v_opt,
                        batch,
                        cfg,
                        self.rng,
                        update_policy=not frozen,
                        demos=self.demos,
                        bc_weight=cfg.bc_weight(self.epoch),
                    )
                except NonFiniteLossError as e:
                    raise TrainingError(
                        f"{cfg.name}: epoch {self.epoch + 1}: {e}; stopped, {self.run_dir / 'latest.pt'} holds the "
                        f"last good state (epoch {self.epoch})"
                    ) from None
                self.learner.eval()
                if self.learner is not self.model:
                    self.model.load_state_dict(self.learner.state_dict())
                t_update = time.perf_counter() - t0
                self.epoch += 1
                n = int(batch["act"].shape[0])
                self.samples += n
                rets = np.concatenate([p["returns"] for p in parts])
                explained = explained_variance(batch["ret"].cpu(), (batch["ret"] - batch["adv"]).cpu())
                outc = {k: sum(p["outcomes"][k] for p in parts) for k in ("arrived", "collided", "timeout")}
                ended = sum(outc.values())
                t_eval = 0.0
                reach = float("nan")
                if cfg.eval_episodes and (self.epoch % cfg.eval_every == 0 or self.epoch == target):
                    t0 = time.perf_counter()
                    reach = reach_rate(
                        self.model,
                        cfg.eval_names,
                        cfg.eval_episodes,
                        deterministic=not cfg.eval_sampled,
                        world_options=cfg.world_options,
                    )
                    t_eval = time.perf_counter() - t0
                    self.last_reach = reach
                self.wall += time.perf_counter() - t_start
                row = {
                    "epoch": self.epoch,
                    "samples": self.samples,
                    "EpRet": float(rets.mean()) if rets.size else float("nan"),
                    "TrainReach": outc["arrived"] / ended if ended else float("nan"),
                    "TrainCollide": outc["collided"] / ended if ended else float("nan"),
                    "TrainTimeout": outc["timeout"] / ended if ended else float("nan"),
                    "ReachRate": reach,
                    "episodes": ended,
                    **stats,
                    "explained_var": explained,
                    **dict(zip(("log_std_v", "log_std_w"), self._mean_log_std(batch), strict=True)),
                    "samples_per_s": n / (t_collect + t_update),
                    "wall_time": self.wall,
                    "t_collect": t_collect,
                    "t_update": t_update,
                    "t_eval": t_eval,
                    **{
                        f"t_{k}": sum(p["times"][k] for p in parts) / n_workers
                        for k in ("sim", "encode", "inference")
                    },
                }
                # ties go to the later checkpoint: the same measured reach after more training
                improved = math.isfinite(reach) and reach >= self.best_reach
                if improved:
                    self.best_reach = reach
                out_of_time = deadline is not None and time.perf_counter() >= deadline
                if self.epoch % cfg.checkpoint_every == 0 or self.epoch == target or out_of_time:
                    workers = {"assignment": assignment, "states": backend.get_state()}
                    atomic_torch_save(self._record(workers), self.run_dir / "latest.pt")
                if improved:
                    atomic_torch_save(self._record(), self.run_dir / "best.pt")
                if math.isfinite(reach):  # atomic_torch_save creates tested/
                    tested = self.run_dir / "tested" / f"epoch_{self.epoch:04d}.pt"
                    atomic_torch_save(policy_record(self._record()), tested)
                self._log_row(row)
                bar.update(1)
                bar.set_postfix(
                    EpRet=f"{row['EpRet']:.0f}",
                    reach=f"{row['TrainReach']:.2f}",
                    test=f"{self.last_reach:.2f}",
                    sps=f"{row['samples_per_s']:.0f}",
                )
                if out_of_time:
                    break
        finally:
            bar.close()
            backend.close()
            if self.tb is not None:
                self.tb.close()
        return row
