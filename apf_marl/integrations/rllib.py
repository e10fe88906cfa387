"""RLlib: the env registered for RLlib's PettingZoo wrapper (its own venv: ``make test-rllib``).

    >>> from apf_marl.integrations.rllib import register
    >>> register("apf_ring", "ring_swap_6uav", max_steps=200)
    >>> config = PPOConfig().environment("apf_ring").multi_agent(
    ...     policies={"shared"}, policy_mapping_fn=lambda agent_id, *args, **kwargs: "shared")

``ray[rllib]`` pins a Gymnasium older than this project's other tools use, so it lives in its
own virtualenv (``.venv-rllib``, built by ``make test-rllib``).  RLlib ends an episode when all
agents are terminated or all truncated; the env truncates every agent of the step at the time
limit (docs/env.md), so a step where one UAV reaches its goal as the rest time out ends it too.
"""

from __future__ import annotations

from typing import Any

import apf_marl

__all__ = ["register"]


def register(name: str, scenario: Any = "crossing_3uav", **overrides: Any) -> str:
    """Register ``apf_marl.parallel_env(scenario, **overrides)`` with Ray Tune as ``name``
    (wrapped in RLlib's ``ParallelPettingZooEnv``); returns ``name``."""
    try:
        from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv
        from ray.tune.registry import register_env
    except ImportError as e:  # pragma: no cover
        raise ImportError("apf_marl.integrations.rllib needs RLlib: make test-rllib builds its venv") from e
    register_env(name, lambda config: ParallelPettingZooEnv(apf_marl.parallel_env(scenario, **overrides)))
    return name
