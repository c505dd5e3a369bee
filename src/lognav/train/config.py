"""Training configuration: one YAML file fully describes a run (saved into its run directory).

Paper values (Table I) are the defaults where the paper gives them; the rest are our choices, each with
its reason in the field description.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from lognav.errors import LognavError
from lognav.policy.networks import METHODS
from lognav.sim.world import check_accel_limits


class ConfigError(LognavError, ValueError):
    """A training config that cannot be used; the message names the file, the field and the reason."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class WorldSpec(_Strict):
    scenario: str = Field(description="scenario name or YAML path")
    worlds: int = Field(default=1, ge=1, description="parallel copies of this world")


class Curriculum(_Strict):
    """Two-stage curriculum (paper, Comb2): `early` worlds until `switch_epoch`, then `scenarios`."""

    switch_epoch: int = Field(ge=0)
    early: list[WorldSpec] = Field(min_length=1)


class Pretrain(_Strict):
    """Imitation warm start before the first PPO epoch (`lognav.train.imitation`): clone ORCA's commands."""

    expert: Literal["orca"] = Field(
        default="orca", description="the privileged ORCA baseline labels the data"
    )
    samples: int = Field(default=40000, ge=1, description="kept robot-steps of demonstrations")
    epochs: int = Field(default=12, ge=1, description="passes of behaviour cloning over the demonstrations")
    noise: tuple[float, float] = Field(
        default=(0.1, 0.3), description="std of the noise on the executed command (v m/s, w rad/s), DART"
    )
    keep: Literal["arrived", "all"] = Field(
        default="arrived", description="drop robots ORCA did not bring home"
    )
    critic_epochs: int = Field(
        default=0,
        ge=0,
        description="first PPO epochs that fit the value network only (the clone's own returns), policy frozen",
    )
    bc_coef: float = Field(
        default=0.0,
        ge=0,
        description="weight of a behaviour-cloning term in the PPO policy loss after the critic warm-up: the actor "
        "mean's squared error to ORCA's raw action on one demonstration minibatch per PPO minibatch (DAPG, "
        "Rajeswaran et al. 2018, keeps its demonstrations in the RL loss the same way); 0: off",
    )
    bc_until: int | None = Field(
        default=None,
        ge=1,
        description="the cloning term's weight falls linearly from bc_coef after the critic warm-up to 0 at this "
        "epoch (None: the run's last epoch)",
    )


class TrainConfig(_Strict):
    name: str = Field(description="run name (default: the config file's stem)")
    method: Literal[METHODS] = Field(description="observation method (lognav.policy.networks.METHODS)")
    scenarios: list[WorldSpec] = Field(
        min_length=1,
        description="paper: Comb1 = crowd + circle, Comb2 = crowd + narrow (our configs: crowd_walls12 for "
        "Comb1's crowd, crowd_walls for Comb2's)",
    )
    curriculum: Curriculum | None = None
    pretrain: Pretrain | None = Field(default=None, description="ours: optional ORCA imitation warm start")
    respawn: bool = Field(
        default=True, description="finished robots get a new start/goal (more samples/step)"
    )
    seed: int = 0
    epochs: int = Field(default=800, ge=1, description="paper: about 800")
    steps_per_epoch: int = Field(
        default=2000, ge=1, description="robot transitions per epoch (Table I: 2000)"
    )
    lr_policy: float = Field(default=3e-4, gt=0, description="Table I")
    lr_value: float = Field(default=1e-3, gt=0, description="Table I")
    anneal_lr: bool = Field(
        default=False,
        description="ours: both learning rates fall linearly, from their value at epoch 1 to 1/epochs of it at the "
        "last epoch (CleanRL's default); off: constant, as in Table I",
    )
    lr_step_epoch: int | None = Field(
        default=None,
        ge=0,
        description="ours: from this epoch (0-based count of finished epochs) on, the policy's learning rate is "
        "multiplied by lr_step_factor; the critic's is not, so it keeps tracking the slower policy. None: off. "
        "Session 11 on logmap-comb1: 100 x 0.25 gave -0.008 Ar on b-e over four paired seeds; 60 x 0.25 gave "
        "+0.079 over three and is in all eight shipped configs since session 12; it costs map-based -0.126 over "
        "two paired seeds (benchmarks/results/session11-trials/, session12-retrain/)",
    )
    lr_step_factor: float = Field(
        default=0.25, gt=0, le=1, description="ours: the policy learning-rate multiplier after lr_step_epoch"
    )
    gamma: float = Field(default=0.99, gt=0, le=1, description="Table I")
    lam: float = Field(default=0.95, ge=0, le=1, description="GAE lambda, Table I")
    clip: float = Field(default=0.2, gt=0, description="PPO clip ratio, Table I")
    update_epochs: int = Field(default=4, ge=1, description="ours: passes over each epoch's batch")
    minibatch_size: int = Field(default=500, ge=1, description="ours: 4 minibatches of the 2000 samples")
    ent_coef: float = Field(default=0.0, ge=0, description="ours: the learned log-std explores enough")
    bound_coef: float = Field(
        default=0.0,
        ge=0,
        description="ours: weight of sum((|raw mean| - 1)+^2), which keeps the policy's raw mean on the "
        "command box; past the box every sample clips to the same command (v = 0), nothing pulls the mean "
        "back and a stalled robot stops exploring (rl_games' bounds loss). 0: off. Session 10 tried 1.0 on "
        "logmap-comb1: the stalls became collisions and Ar fell (benchmarks/results/session10-trials/)",
    )
    max_grad_norm: float = Field(default=0.5, gt=0, description="ours: per network")
    norm_adv: bool = Field(default=True, description="ours: advantages normalised per minibatch")
    target_kl: float | None = Field(
        default=0.03, description="ours: stop the update passes early past this KL"
    )
    reward_scale: float = Field(
        default=0.01, gt=0, description="ours: rewards x0.01 for learning (logs unscaled)"
    )
    progress_distance: Literal["euclidean", "geodesic"] = Field(
        default="euclidean",
        description="distance to the goal in the progress reward: 'euclidean' (the paper's) or 'geodesic' "
        "(ours, session 15 trial: the shortest path round the walls, lognav.envs.reward.GoalDistance)",
    )
    robot_margin: float = Field(
        default=0.0,
        ge=0,
        le=0.2,
        description="ours (session 35 trial): in the PPO training worlds only, two robots count as collided "
        "(-500, episode over) when their centres are closer than 0.34 m + this margin (m); the warm start's "
        "ORCA demonstrations, the in-training test and every evaluation keep the true 0.34 m. 0: off. 0.06 on "
        "logmap-comb1 moved b-e by +0.011 over five paired seeds (benchmarks/results/session35-margin/)",
    )
    accel_limits: tuple[float, float] | None = Field(
        default=None,
        description="ours (session 49 trial): the robots' acceleration limits (m/s^2 for v, rad/s^2 for w) in every "
        "world of the run, the PPO worlds, the warm start's ORCA demonstrations and the in-training test "
        "(`World(accel_limits=...)`: a 0.1 s step moves v and w by at most these x 0.1). The paper's simulator "
        "(img_env) uses [2.0, 3.0]; None: commands apply at once, as in Table II's worlds",
    )
    log_std_init: float = Field(default=-0.5, description="ours: initial std 0.61 in raw-action units")
    mean_squash: Literal["none", "tanh"] = Field(
        default="none",
        description="'none' (ours, unbounded action mean) or 'tanh' (session 27 trial: the mean kept inside "
        "the clip box, i.e. sigmoid v / tanh w as in Long et al. 2018; lognav.policy.networks)",
    )
    std_mode: Literal["parameter", "state"] = Field(
        default="parameter",
        description="'parameter' (DESIGN: the log-std is a standalone learned parameter) or 'state' (session 37 "
        "trial: plus a zero-initialised linear map of the actor's last hidden layer, read detached; the paper "
        "says the log-std 'is generated by a standalone network'; lognav.policy.networks)",
    )
    channels: list[int] = Field(
        default=[16, 32, 64], min_length=3, max_length=3, description="map conv widths"
    )
    n_frames: int = Field(default=3, ge=1, description="paper: 3")
    frame_stride: int = Field(
        default=1, ge=1, description="ours: steps between stacked frames (1: consecutive, the paper's)"
    )
    goal_frames: int = Field(
        default=1,
        ge=1,
        description="goal vectors stacked in the observation, frame_stride steps apart (1: the current goal "
        "only, every shipped model; 3: the paper's code, DRL-Navigation's state_batch; session 42 trial)",
    )
    workers: int = Field(default=2, ge=0, description="rollout processes (0: collect in the learner process)")
    backend: Literal["local", "ray"] = "local"
    address: str | None = Field(
        default=None, description="Ray cluster address (backend ray); None: local Ray"
    )
    threads: int = Field(default=2, ge=1, description="torch threads of the learner")
    device: Literal["cpu", "cuda"] = Field(
        default="cpu", description="where the PPO update runs (the rollout workers always run on CPU)"
    )
    bf16: bool = Field(
        default=False, description="bfloat16 autocast in the update (~1.7x on CPU; off until shown to learn)"
    )
    eval_every: int = Field(default=20, ge=1, description="paper: test every 20 epochs")
    eval_episodes: int = Field(default=20, ge=0, description="paper: 20 test episodes")
    eval_scenarios: list[str] | None = Field(default=None, description="default: the training scenarios")
    eval_sampled: bool = Field(
        default=False,
        description="ours: test with actions sampled from the policy's Gaussian (seeded per episode, as "
        "`lognav reproduce --sampled`, Table II's protocol) instead of its mean",
    )
    checkpoint_every: int = Field(default=1, ge=1, description="epochs between 'latest' checkpoints")

    @model_validator(mode="after")
    def _check(self):
        if self.minibatch_size > self.steps_per_epoch:
            raise ValueError(f"minibatch_size {self.minibatch_size} > steps_per_epoch {self.steps_per_epoch}")
        check_accel_limits(self.accel_limits)  # ValueError -> ConfigError naming the field
        return self

    def bc_weight(self, epoch: int) -> float:
        """Weight of the cloning term in the update after `epoch` finished epochs (0-based); 0 when off."""
        pc = self.pretrain
        if pc is None or pc.bc_coef == 0.0 or epoch < pc.critic_epochs:
            return 0.0
        until = pc.bc_until or self.epochs
        if until <= pc.critic_epochs:
            return 0.0
        return pc.bc_coef * max(0.0, 1.0 - (epoch - pc.critic_epochs) / (until - pc.critic_epochs))

    @property
    def world_options(self) -> dict:
        """Extra `World` arguments of every world of the run (the physics): `{}` or `{"accel_limits": ...}`."""
        return {} if self.accel_limits is None else {"accel_limits": check_accel_limits(self.accel_limits)}

    @property
    def eval_names(self) -> list[str]:
        return self.eval_scenarios or [w.scenario for w in self.scenarios]

    def worlds_for_epoch(self, epoch: int) -> list[WorldSpec]:
        if self.curriculum is not None and epoch < self.curriculum.switch_epoch:
            return self.curriculum.early
        return self.scenarios


def load_config(path: str | Path, *, resolve_scenarios: bool = True, **overrides) -> TrainConfig:
    """Read and validate a config file; `overrides` (not None) replace fields. Raises ConfigError.
    `resolve_scenarios=False` checks the fields only, not that the scenario files exist from here."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"{p}: config file not found")
    try:
        data = yaml.safe_load(p.read_text())
    except yaml.YAMLError as e:
        raise ConfigError(f"{p}: invalid YAML: {e}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{p}: expected a mapping of fields at the top level")
    data.setdefault("name", p.stem)
    data.update({k: v for k, v in overrides.items() if v is not None})
    return validate_config(data, str(p), resolve_scenarios=resolve_scenarios)


def validate_config(data: dict, source: str = "<config>", *, resolve_scenarios: bool = True) -> TrainConfig:
    try:
        cfg = TrainConfig.model_validate(data)
    except ValidationError as e:
        lines = []
        for err in e.errors():
            loc = ".".join(str(x) for x in err["loc"]) or "<top level>"
            lines.append(f"{source}: field '{loc}': {err['msg'].removeprefix('Value error, ')}")
        raise ConfigError("\n".join(lines)) from None
    if not resolve_scenarios:
        return cfg
    from lognav.scenarios.schema import ScenarioError, resolve_path

    specs = cfg.scenarios + (cfg.curriculum.early if cfg.curriculum else [])
    for name in [w.scenario for w in specs] + cfg.eval_names:
        try:
            resolve_path(name)
        except ScenarioError as e:
            raise ConfigError(f"{source}: field 'scenarios': {e}") from None
    return cfg


def save_config(cfg: TrainConfig, path: str | Path) -> None:
    Path(path).write_text(yaml.safe_dump(cfg.model_dump(mode="json"), sort_keys=False))
