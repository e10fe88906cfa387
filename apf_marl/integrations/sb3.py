"""Stable-Baselines3: one VecEnv slot per UAV, and SB3's ``evaluate_policy`` on an APF.

    >>> from apf_marl.integrations.sb3 import vec_env
    >>> venv = vec_env("monte_carlo_5km_swarm", n_envs=4, seed=0)   # 4 × 8 slots
    >>> model = stable_baselines3.PPO("MlpPolicy", venv).learn(10_000)

PettingZoo's own SB3 route (SuperSuit's ``pettingzoo_env_to_vec_env_v1``) breaks on envs whose
agents finish at different steps (SuperSuit's ``black_death_v3``); :class:`SwarmVecEnv` handles
them itself (docs/training.md).  A scripted controller is an SB3 policy too: it has ``predict``,
so ``evaluate_policy(controllers.make("negotiated_apf", gym_env), gym_env)`` scores it.
"""

from __future__ import annotations

from typing import Any

import apf_marl

__all__ = ["vec_env"]


def vec_env(scenario: Any = "crossing_3uav", n_envs: int = 1, seed: int = 0, **overrides: Any) -> Any:
    """``n_envs`` copies of ``apf_marl.parallel_env(scenario, **overrides)`` as one SB3 VecEnv with a
    slot per (env, UAV), reset seeds drawn from ``seed`` (:class:`~apf_marl.training.vec_env.SwarmVecEnv`)."""
    from apf_marl.training.vec_env import SwarmVecEnv

    return SwarmVecEnv([lambda: apf_marl.parallel_env(scenario, **overrides)] * n_envs, seed=seed)
