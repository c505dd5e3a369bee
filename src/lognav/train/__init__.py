"""PPO / DPPO training: config, rollout workers and backends, GAE, the update, the training loop."""

from lognav.train.config import ConfigError, TrainConfig, load_config
from lognav.train.trainer import Trainer, TrainingError

__all__ = ["ConfigError", "TrainConfig", "Trainer", "TrainingError", "load_config"]
