"""A penalty on the policy's mean action beyond the action bounds (``TrainConfig.bound_loss``).

The env clips every command to [−1, 1] (docs/env.md), and SB3's PPO clips the Gaussian's sample
before it steps the env but scores the unclipped sample's log-probability.  Once the mean of a
channel sits far beyond a bound, nearly every sample is clipped to the bound: a different value
of the channel is almost never flown, so the advantages carry no signal about it and nothing
pulls the mean back.  The single-UAV policies of ``baselines/rl`` fly their speed channel this
way (a mean near +2 with σ ≈ 0.26: v_max in 95 % of steps, also beside obstacles, where the
negotiated APF slows).  rl_games' continuous PPO adds a *bound loss* for this, the squared excess
of the mean over a soft bound of 1.1, summed over the channels; this module adds the same term
to SB3's PPO loss with the weight ``bound_loss``.

How, without a copy of SB3's ``PPO.train``: that loss is ``policy + ent_coef·(−mean H) +
vf_coef·value``, with H what the policy's ``evaluate_actions`` returns as the entropy.
:class:`BoundedMeanPolicy` returns ``entropy_weight·H − bound_weight·excess`` there, and the
trainer sets PPO's ``ent_coef`` to 1 (the run's own ``ent_coef`` becomes ``entropy_weight``), so the
loss gains ``bound_weight·mean(excess)`` and keeps the entropy bonus it had.  SB3's logged
``train/entropy_loss`` is then that sum's negative mean, not the entropy alone.
"""

from __future__ import annotations

from typing import Any

import torch as th
from stable_baselines3.common.policies import ActorCriticPolicy

__all__ = ["SOFT_BOUND", "BoundedMeanPolicy", "bound_excess"]

SOFT_BOUND = 1.1
"""|mean| up to which a channel is not charged (rl_games' ``soft_bound``): the actions' bound
[−1, 1] and a margin, so that a mean at the bound, which flies the bound, costs nothing."""


def bound_excess(mean: th.Tensor, soft_bound: float = SOFT_BOUND) -> th.Tensor:
    """``(B, channels)`` means → ``(B,)`` Σ over channels of max(0, |mean| − soft_bound)²."""
    return (th.relu(mean - soft_bound) ** 2 + th.relu(-soft_bound - mean) ** 2).sum(dim=-1)


class BoundedMeanPolicy(ActorCriticPolicy):
    """SB3's ``MlpPolicy`` whose entropy term also charges the mean action beyond ±:data:`SOFT_BOUND`
    (module doc).  ``entropy_weight``: the run's ``ent_coef``; ``bound_weight``: its ``bound_loss``.
    Flying is unchanged: the actor, its mean and σ are the ``MlpPolicy``'s."""

    def __init__(self, *args: Any, entropy_weight: float = 0.0, bound_weight: float = 0.0, **kwargs: Any) -> None:
        self.entropy_weight = float(entropy_weight)
        self.bound_weight = float(bound_weight)
        self._mean: th.Tensor | None = None
        super().__init__(*args, **kwargs)

    def _get_action_dist_from_latent(self, latent_pi: th.Tensor) -> Any:
        distribution = super()._get_action_dist_from_latent(latent_pi)
        self._mean = distribution.distribution.mean  # the action net's output, before any clipping
        return distribution

    def evaluate_actions(self, obs: Any, actions: th.Tensor) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        values, log_prob, entropy = super().evaluate_actions(obs, actions)
        assert self._mean is not None and entropy is not None  # a Gaussian policy has both
        return values, log_prob, self.entropy_weight * entropy - self.bound_weight * bound_excess(self._mean)
