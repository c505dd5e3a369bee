"""PettingZoo `ParallelEnv` over a lognav `World`: one agent per robot, agents leave when they finish.

Observation per agent (method "scan", until an encoder is chosen): {"scan": (960,) float32 metres,
"goal": (3,) float32 goal x, y in the robot frame (m) and its bearing (rad)}. With `method=` one of the
encoder names of `lognav.sensing` (logmap, gridmap, sensor, angular), the observation is that encoder's
stacked frames (`n_frames`, `frame_stride` steps apart) plus the goal features (`goal_frames` of them
stacked the same way, `(3 * goal_frames,)`). Reward: `paper_reward`.
Arrival and collision are terminations; the scenario's time limit is a truncation.
`infos[agent]["outcome"]` is "arrived", "collided" (with "collision_kind": static / robot / pedestrian) or
"timeout" on the agent's last step.
"""

from __future__ import annotations

import functools

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from lognav.envs.reward import paper_reward
from lognav.sensing import ENCODERS, ObservationBuilder, goal_features
from lognav.sim import MAX_RANGE, N_BEAMS, V_MAX, W_MAX, World
from lognav.sim.constants import COLLISION_KIND_NAMES


class LogNavParallelEnv(ParallelEnv):
    metadata = {"name": "lognav_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(
        self,
        scenario: str = "crowd",
        seed: int | None = None,
        method: str = "scan",
        n_frames: int = 3,
        frame_stride: int = 1,
        goal_frames: int = 1,
        render_mode: str | None = None,
        **world_kwargs,
    ):
        self.world = World.from_scenario(scenario, seed=seed, **world_kwargs)
        self.method = method
        self.render_mode = render_mode
        self.possible_agents = [f"robot_{i}" for i in range(self.world.n)]
        self.agent_index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents: list[str] = []
        if method == "scan":
            self._builder = None
            self._obs_space = spaces.Dict(
                {
                    "scan": spaces.Box(0.0, MAX_RANGE, (N_BEAMS,), np.float32),
                    "goal": spaces.Box(-np.inf, np.inf, (3,), np.float32),
                }
            )
        else:
            if method not in ENCODERS:
                raise ValueError(f"unknown method '{method}': choose 'scan' or one of {sorted(ENCODERS)}")
            self._builder = ObservationBuilder(method, self.world.n, n_frames, frame_stride, goal_frames)
            self._obs_space = self._builder.observation_space
        self._act_space = spaces.Box(
            np.array([0.0, -W_MAX], np.float32), np.array([V_MAX, W_MAX], np.float32)
        )

    @functools.cache  # noqa: B019 - one space object per agent, as PettingZoo expects
    def observation_space(self, agent):
        return self._obs_space

    @functools.cache  # noqa: B019
    def action_space(self, agent):
        return self._act_space

    def _observe(self, reset: bool) -> dict[str, np.ndarray]:
        w = self.world
        goal = goal_features(w.poses, w.goals)
        if self._builder is None:
            return {"scan": w.scans.copy(), "goal": goal}
        if reset:
            return self._builder.reset(w.scans, w.poses, w.goals)
        return self._builder(w.scans, w.poses, w.goals)

    def _split(self, obs, agents):
        return {a: {k: v[self.agent_index[a]] for k, v in obs.items()} for a in agents}

    def reset(self, seed: int | None = None, options: dict | None = None):
        self.world.reset(seed)
        self.agents = list(self.possible_agents)
        self._prev_dist = self.world.goal_distances()
        obs = self._observe(reset=True)
        return self._split(obs, self.agents), {a: {} for a in self.agents}

    def step(self, actions: dict):
        w = self.world
        act = np.zeros((w.n, 2))
        for a, u in actions.items():
            act[self.agent_index[a]] = u
        was_active = w.active.copy()
        w.step(act)
        dist = w.goal_distances()
        reward = paper_reward(self._prev_dist, dist, w.arrived, w.collided)
        self._prev_dist = dist
        obs = self._observe(reset=False)
        agents = self.agents
        rewards, terms, truncs, infos = {}, {}, {}, {}
        for a in agents:
            i = self.agent_index[a]
            rewards[a] = float(reward[i]) if was_active[i] else 0.0
            terms[a] = bool(w.arrived[i] or w.collided[i])
            truncs[a] = bool(w.timed_out[i])
            info = {}
            if w.arrived[i]:
                info["outcome"] = "arrived"
            elif w.collided[i]:
                info = {
                    "outcome": "collided",
                    "collision_kind": COLLISION_KIND_NAMES[int(w.collision_kind[i])],
                }
            elif w.timed_out[i]:
                info["outcome"] = "timeout"
            infos[a] = info
        self.agents = [a for a in agents if not (terms[a] or truncs[a])]
        return self._split(obs, agents), rewards, terms, truncs, infos

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from lognav.eval.render import world_frame

        return world_frame(self.world)

    def close(self):
        pass


def parallel_env(scenario: str = "crowd", **kwargs) -> LogNavParallelEnv:
    """A PettingZoo ParallelEnv of the named scenario (or YAML path); kwargs go to LogNavParallelEnv."""
    return LogNavParallelEnv(scenario, **kwargs)
