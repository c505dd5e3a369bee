"""The paper's Table II ("TEST RESULT") as data, and how its environments map onto lognav scenarios.

Env. a = env_a_crowd + env_a_narrow (Fig. 5a; Comb2 models, reported separately and pooled as "Env. a"),
b = circle1, c = circle2, d = cross, e = corridor (Comb1 models). The paper tests 50 episodes per scenario.
"""

from __future__ import annotations

METHODS = ("sensor", "gridmap", "angular", "logmap")
"""lognav method names, in the paper's row order."""

METHOD_LABELS = {
    "sensor": "sensor-level",
    "gridmap": "map-based",
    "angular": "angular map",
    "logmap": "logarithmic map",
}
"""The paper's name of each method."""

ENVS = {
    "a": {"combo": "comb2", "scenarios": ("env_a_crowd", "env_a_narrow")},
    "b": {"combo": "comb1", "scenarios": ("circle1",)},
    "c": {"combo": "comb1", "scenarios": ("circle2",)},
    "d": {"combo": "comb1", "scenarios": ("cross",)},
    "e": {"combo": "comb1", "scenarios": ("corridor",)},
}
"""Table II environment -> training combination of the models tested there and the lognav scenarios."""


def env_a_pooled(result: dict) -> float:
    """Env. a's Ar over both halves' robot-episodes, as `lognav reproduce` pools it, from one `lognav eval
    --json` result (or any {scenario: metrics} with ``n_arrived`` and ``n_robot_episodes``)."""
    halves = ENVS["a"]["scenarios"]
    return sum(result[h]["n_arrived"] for h in halves) / sum(result[h]["n_robot_episodes"] for h in halves)


TABLE_II = {
    "a": {
        "sensor": (0.723, 0.636, 4.889),
        "gridmap": (0.795, 0.578, 4.826),
        "angular": (0.757, 0.569, 4.697),
        "logmap": (0.905, 0.5304, 5.025),
    },
    "b": {
        "sensor": (0.884, 0.571, 15.100),
        "gridmap": (0.893, 0.558, 19.073),
        "angular": (0.885, 0.526, 19.806),
        "logmap": (0.913, 0.515, 13.952),
    },
    "c": {
        "sensor": (0.626, 0.610, 13.949),
        "gridmap": (0.626, 0.643, 19.210),
        "angular": (0.746, 0.608, 17.518),
        "logmap": (0.808, 0.523, 11.667),
    },
    "d": {
        "sensor": (0.620, 0.685, 6.141),
        "gridmap": (0.815, 0.614, 5.179),
        "angular": (0.600, 0.656, 4.923),
        "logmap": (0.940, 0.606, 5.178),
    },
    "e": {
        "sensor": (0.533, 0.681, 6.308),
        "gridmap": (0.553, 0.674, 6.521),
        "angular": (0.607, 0.634, 6.284),
        "logmap": (0.860, 0.628, 6.380),
    },
}
"""Paper Table II: env -> method -> (Ar, Aav rad/s, Atd m)."""


def paper_numbers(env: str, method: str) -> dict | None:
    """`{"Ar", "Aav", "Atd"}` of the paper for `env` (a-e) and `method`, None when the paper has no row."""
    row = TABLE_II.get(env, {}).get(method)
    return None if row is None else dict(zip(("Ar", "Aav", "Atd"), row, strict=True))
