"""The controller contract: observations of all live agents in, one action each out."""

from __future__ import annotations

from typing import Any

import numpy as np

from apf_marl.controllers.params import ControllerError, load_params
from apf_marl.environment.observation import ObservationLayout
from apf_marl.scenarios.spec import Scenario

__all__ = ["Controller"]


class Controller:
    """Base of every scripted controller.

    ``act(observations)`` maps ``{agent: observation}`` to ``{agent: action}`` for all live
    agents at once; each agent's action depends only on its own observation (which carries what
    it received over the link) and on its own memory.  ``predict`` is Stable-Baselines3's
    ``PolicyPredictor`` seam, so ``evaluate_policy`` can drive a controller on a single-agent
    env.  Subclasses implement :meth:`act_batch`.
    """

    name = "controller"
    Params: type | None = None

    def __init__(
        self,
        env: Any = None,
        *,
        scenario: Scenario | None = None,
        layout: ObservationLayout | None = None,
        **params: Any,
    ) -> None:
        if self.Params is not None:
            self.params = load_params(self.Params, self.name, params)
        elif params:
            raise ControllerError(f"{self.name}: takes no parameters, got {sorted(params)}")
        if env is not None:
            if not hasattr(env, "layout"):  # a wrapped env (gymnasium.make, PettingZoo or SuperSuit wrappers)
                env = getattr(env, "unwrapped", env)
            if not (hasattr(env, "scenario") and hasattr(env, "layout")):
                raise ValueError(f"a controller needs an apf_marl env (or one wrapping it), got {type(env).__name__}")
            scenario, layout = env.scenario, env.layout
        if scenario is None or layout is None:
            raise ValueError("a controller needs an env, or both scenario= and layout=")
        self.scenario = scenario
        self.layout = layout
        u = scenario.uav
        self.low = np.array([u.speed[0], u.turn_rate[0], u.climb_rate[0]])
        self.high = np.array([u.speed[1], u.turn_rate[1], u.climb_rate[1]])
        self.gamma_bounds = tuple(u.flight_path_angle)
        self.dt = scenario.dt
        constant = getattr(getattr(self, "params", None), "heading_time_constant", 0.0)
        self.response_time = max(float(constant), self.dt)
        """The time in which the command turns the UAV onto the force (``forces.force_to_action``)."""
        speed_constant = float(getattr(getattr(self, "params", None), "speed_time_constant", 0.0))
        self.speed_gain = min(1.0, self.dt / speed_constant) if speed_constant > 0 else 1.0
        """The fraction of the way to the desired speed the command goes each step."""
        self.action_size = 3 + layout.message_size
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        """Forget per-agent memory; ``seed`` seeds any randomness the controller uses."""
        self.rng = np.random.default_rng(seed)
        self.memory: dict[str, dict[str, Any]] = {}

    def act(self, observations: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        agents = list(observations)
        if not agents:
            return {}
        batch = np.array([observations[a] for a in agents], dtype=np.float64)  # one call: a third of np.stack's cost
        actions = self.act_batch(batch, agents)
        return {a: actions[i] for i, a in enumerate(agents)}

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        """``(N, obs_size)`` → ``(N, 3 + m)`` float32 actions in [-1, 1]."""
        raise NotImplementedError

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3 ``predict``: one observation ``(obs_size,)`` or a batch ``(n_envs, obs_size)``.

        Rows of a batch are treated as separate agents ``env_0, env_1, ...``; their memory is
        cleared where ``episode_start`` is true.
        """
        obs = np.asarray(observation, dtype=np.float64)
        single = obs.ndim == 1
        batch = obs[None] if single else obs
        keys = [f"env_{i}" for i in range(batch.shape[0])]
        if episode_start is not None:
            for k, start in zip(keys, np.atleast_1d(episode_start)):
                if start:
                    self.memory.pop(k, None)
        actions = self.act_batch(batch, keys)
        return (actions[0] if single else actions), state
