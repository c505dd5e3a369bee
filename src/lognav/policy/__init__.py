"""Networks for each observation method, the action mapping, and checkpoint I/O."""

from lognav.policy.actions import from_command, to_command
from lognav.policy.checkpoint import CheckpointError, Policy, load_policy
from lognav.policy.networks import METHODS, ActorCritic

__all__ = ["METHODS", "ActorCritic", "CheckpointError", "Policy", "from_command", "load_policy", "to_command"]
