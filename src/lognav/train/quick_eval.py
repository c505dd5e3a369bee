"""The in-training test (paper: every 20 epochs, 20 test episodes): reach rate of the policy.

It runs the evaluation's own episode runner (`lognav.eval.runner`) with the live network wrapped as a
`Policy`, so training tests and `lognav eval` measure the same thing the same way.
"""

from __future__ import annotations

from lognav.eval.controllers import LearnedController
from lognav.eval.runner import evaluate
from lognav.policy.checkpoint import Policy

EVAL_SEED_BASE = 1_000_000
"""Test episodes use seeds EVAL_SEED_BASE + i, disjoint from the training streams."""


def reach_rate(model, scenarios: list[str], episodes: int, deterministic: bool = True) -> float:
    """Fraction of robot-episodes that arrive without collision, over `episodes` per scenario.

    `deterministic=False` samples the actions, seeded per episode (`LearnedController`), as Table II does.
    """
    ctrl = LearnedController(Policy(model), "training-test", deterministic=deterministic)
    arrived = total = 0
    for name in scenarios:
        res = evaluate(ctrl, name, episodes, EVAL_SEED_BASE, progress=False, keep_first_trails=False)
        arrived += sum(int((r.arrived & ~r.collided).sum()) for r in res.records)
        total += sum(r.arrived.size for r in res.records)
    return arrived / max(total, 1)
