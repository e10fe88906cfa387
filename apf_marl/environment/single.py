"""A Gymnasium env for one UAV: the same world, sensing and action contract as the ParallelEnv."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from apf_marl.environment.parallel import UavSwarmEnv

__all__ = ["SingleUavEnv"]


class SingleUavEnv(gym.Env):
    """One UAV of a single-agent scenario as a ``gymnasium.Env``.

    ## Description
    A thin adapter over :class:`~apf_marl.environment.UavSwarmEnv`: the same kinematics,
    obstacles, wind, sensing and rewards (docs/env.md); the scenario must have exactly one agent
    (or a generator that draws one, like ``monte_carlo_5km``).

    ## Action Space / Observation Space
    The agent's spaces of the ParallelEnv (``Box(-1, 1, (3 + m,))`` and the documented
    observation vector); ``decode(obs)`` names the slots.

    ## Episode End
    ``terminated`` at the goal, a collision or leaving the bounds; ``truncated`` at
    ``max_steps``; ``info`` is the ParallelEnv's info of the agent.

    ## Arguments
    ``scenario`` (default ``"u_trap"``), ``render_mode``, and scenario ``**overrides``.

    ## Version History
    * v0: initial release (registered as ``apf_marl/SingleUav-v0``).
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 10}

    def __init__(self, scenario: Any = "u_trap", render_mode: str | None = None, **overrides: Any) -> None:
        self._env = UavSwarmEnv(scenario, render_mode=render_mode, **overrides)
        if len(self._env.possible_agents) != 1:
            raise ValueError(
                f"SingleUavEnv needs a scenario with exactly one agent, "
                f"{self._env.scenario.name!r} has {len(self._env.possible_agents)}"
            )
        self.agent = self._env.possible_agents[0]
        self.observation_space = self._env.observation_space(self.agent)
        self.action_space = self._env.action_space(self.agent)
        self.render_mode = render_mode

    @property
    def scenario(self):
        return self._env.scenario

    @property
    def world(self):
        return self._env.world

    @property
    def layout(self):
        """The observation layout (what a controller reads)."""
        return self._env.layout

    def decode(self, observation: np.ndarray) -> dict[str, Any]:
        return self._env.decode(observation)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        obs, infos = self._env.reset(seed=seed, options=options)
        return obs[self.agent], infos[self.agent]

    def step(self, action: np.ndarray):
        obs, rew, term, trunc, infos = self._env.step({self.agent: action})
        a = self.agent
        return obs[a], rew[a], term[a], trunc[a], infos[a]

    def render(self):
        return self._env.render()

    def close(self) -> None:
        self._env.close()
