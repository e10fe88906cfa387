"""TorchRL: ``PettingZooWrapper`` set up so that each UAV's episode ends at its own step.

    >>> from apf_marl.integrations.torchrl import torchrl_env
    >>> env = torchrl_env("ring_swap_6uav")            # one group "uav", the global state as "state"
    >>> rollout = env.rollout(1500, break_when_any_done=False)

TorchRL's defaults reset the whole env when the first UAV finishes (``done_on_any``) and turn
every info into a tensor.  Here: ``use_mask=True`` and ``done_on_any=False`` (a finished UAV's
entries are masked, ``("uav", "mask")``, until every UAV has finished), ``return_state=True``
(``env.state()`` for centralised critics, docs/env.md) and the env's ``numeric_infos`` (its infos
without the string fields).  Actions TorchRL sends for finished UAVs are ignored by the env.
"""

from __future__ import annotations

from typing import Any

import apf_marl

__all__ = ["torchrl_env"]


def torchrl_env(scenario: Any = "crossing_3uav", *, return_state: bool = True, device: str = "cpu",
                seed: int | None = None, **overrides: Any) -> Any:
    """A ``torchrl.envs.PettingZooWrapper`` over ``apf_marl.parallel_env(scenario, **overrides)``."""
    try:
        from torchrl.envs import PettingZooWrapper
    except ImportError as e:  # pragma: no cover
        raise ImportError("apf_marl.integrations.torchrl needs TorchRL: pip install 'apf-marl[torchrl]'") from e
    env = apf_marl.parallel_env(scenario, numeric_infos=True, **overrides)
    return PettingZooWrapper(env=env, use_mask=True, done_on_any=False, return_state=return_state,
                             categorical_actions=False, device=device, seed=seed)
