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


def arrival_counts(
    model,
    scenarios: list[str],
    episodes: int,
    deterministic: bool = True,
    world_options: dict | None = None,
) -> dict[str, list[tuple[int, int]]]:
    """`{scenario: [(robots arrived without collision, robots)] per episode}` of the in-training test.

    `deterministic=False` samples the actions, seeded per episode (`LearnedController`), as Table II does.
    `world_options`: the run's physics (`TrainConfig.world_options`; none: Table II's worlds).
    """
    ctrl = LearnedController(Policy(model), "training-test", deterministic=deterministic)
    counts = {}
    for name in scenarios:
        res = evaluate(
            ctrl,
            name,
            episodes,
            EVAL_SEED_BASE,
            progress=False,
            keep_first_trails=False,
            world_options=world_options,
        )
        counts[name] = [(int((r.arrived & ~r.collided).sum()), int(r.arrived.size)) for r in res.records]
    return counts


def reach_rate(
    model, scenarios: list[str], episodes: int, deterministic: bool = True, world_options: dict | None = None
) -> float:
    """Fraction of robot-episodes that arrive without collision, over `episodes` per scenario
    (`arrival_counts` pooled over scenarios and episodes)."""
    counts = arrival_counts(model, scenarios, episodes, deterministic, world_options)
    rows = [c for per_episode in counts.values() for c in per_episode]
    return sum(ok for ok, _ in rows) / max(sum(n for _, n in rows), 1)
