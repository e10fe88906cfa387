"""apf-marl: a PettingZoo benchmark of 3D UAV collision avoidance.

    >>> import apf_marl
    >>> env = apf_marl.parallel_env()                 # crossing_3uav, seed 000 §3.1
    >>> observations, infos = env.reset(seed=0)
"""

from __future__ import annotations

from typing import Any

import gymnasium

from apf_marl import scenarios
from apf_marl.environment import UavSwarmEnv, decode

__version__ = "0.1.0"
__all__ = ["UavSwarmEnv", "decode", "env", "parallel_env", "scenarios", "vector_env", "__version__"]

# The single-UAV Gymnasium env: gymnasium.make("apf_marl/SingleUav-v0", scenario="u_trap")
if "apf_marl/SingleUav-v0" not in gymnasium.registry:
    gymnasium.register(id="apf_marl/SingleUav-v0", entry_point="apf_marl.environment.single:SingleUavEnv")


def parallel_env(scenario: Any = "crossing_3uav", render_mode: str | None = None, **overrides: Any) -> UavSwarmEnv:
    """The native PettingZoo ParallelEnv for ``scenario`` (name, path, dict or Scenario).

    ``overrides`` patch the scenario before validation, e.g. ``link={"delay": 0.5}``.
    """
    return UavSwarmEnv(scenario, render_mode=render_mode, **overrides)


def vector_env(scenario: Any = "crossing_3uav", num_envs: int = 1, **overrides: Any):
    """``num_envs`` independent worlds of ``scenario`` stepped together, arrays ``(B, N, ...)``
    (:class:`apf_marl.environment.vector.UavSwarmVectorEnv`): env b of ``reset(seed=s)`` is the
    world of ``parallel_env(scenario).reset(seed=s + b)``, bit for bit."""
    from apf_marl.environment.vector import UavSwarmVectorEnv

    return UavSwarmVectorEnv(scenario, num_envs=num_envs, **overrides)


def env(scenario: Any = "crossing_3uav", render_mode: str | None = None, **overrides: Any):
    """The AEC form of :func:`parallel_env` (PettingZoo's ``parallel_to_aec``)."""
    from pettingzoo.utils.conversions import parallel_to_aec

    return parallel_to_aec(parallel_env(scenario, render_mode=render_mode, **overrides))
