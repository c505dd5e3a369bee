"""Standard multi-agent interface (PettingZoo ParallelEnv) over the lognav world."""

from lognav.envs.parallel import LogNavParallelEnv, parallel_env
from lognav.envs.reward import paper_reward

__all__ = ["LogNavParallelEnv", "paper_reward", "parallel_env"]
