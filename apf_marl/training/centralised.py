"""A centralised critic for the shared swarm policy (MAPPO: Yu et al., "The Surprising
Effectiveness of PPO in Cooperative Multi-Agent Games", NeurIPS 2022).

The actor flies on what a UAV has: its :class:`~apf_marl.training.features.PolicyFeatures`, whose
neighbours come over the delayed, lossy link. The critic only scores states during training, so
it may see more: MAPPO's agent-specific global state, here every other UAV of the world as it is
now (no delay, no loss, no range limit), in the UAV's heading frame. The env appends that block
(:class:`CriticView`) to each slot's features; :class:`CentralisedCriticPolicy` feeds the actor
the first ``actor_inputs`` values only and the critic all of them, so evaluation, which calls the
actor alone, fills the block with zeros (:class:`~apf_marl.training.policy.LearnedPolicy`).

Why our own: SB3 has no centralised critic, and TorchRL's MAPPO would bring its own trainer, not
this benchmark's run folders, checkpoints and ``reproduce``; the SB3 route needs only a policy
whose two heads read different slices of one input.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
import torch as th
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import MlpExtractor
from torch import nn

from apf_marl import _libm
from apf_marl.training.features import CLIP
from apf_marl.training.frames import to_heading_frame_3d

__all__ = ["CENTRALISED_SLOT_SIZE", "CentralisedCriticPolicy", "CriticView", "SplitMlpExtractor"]

CENTRALISED_SLOT_SIZE = 8
"""Per other UAV: relative position/ρ0 (3), relative velocity/v_max (3), tanh(its goal distance/ρ0),
and a flag that it flies."""


class CriticView:
    """The critic's block of one slot: every other UAV of ``n_agents``, nearest first, those that
    no longer fly last and all zeros (``(B·N, (N − 1)·8)``; :data:`CENTRALISED_SLOT_SIZE`).

    ``reach`` ρ0 and ``v_max`` scale lengths and velocities as the actor's features do; values are
    clipped to the same ±5."""

    def __init__(self, n_agents: int, reach: float, v_max: float) -> None:
        self.n_agents = int(n_agents)
        self.reach, self.v_max = float(reach), float(v_max)
        self.size = (self.n_agents - 1) * CENTRALISED_SLOT_SIZE

    def __call__(self, worlds: Sequence[Any], alive: np.ndarray) -> np.ndarray:
        """``worlds``: each env's :class:`~apf_marl.world.world.World`; ``alive`` ``(B, N)``: the
        UAVs still flying."""
        n, b = self.n_agents, len(worlds)
        position = np.stack([w.position for w in worlds])  # (B, N, 3)
        velocity = np.stack([w.velocity for w in worlds])
        heading = np.stack([w.heading for w in worlds])
        goal = np.sqrt(np.square(np.stack([w.goal for w in worlds]) - position).sum(axis=-1))
        flying = np.asarray(alive, dtype=bool)
        cos, sin = np.cos(heading)[:, :, None], np.sin(heading)[:, :, None]
        rel = position[:, None, :, :] - position[:, :, None, :]  # [b, i, j]: UAV j seen from UAV i
        block = np.concatenate([to_heading_frame_3d(rel, cos, sin, self.reach),
                                to_heading_frame_3d(velocity[:, None] - velocity[:, :, None], cos, sin, self.v_max),
                                np.broadcast_to(_libm.tanh(goal / self.reach)[:, None, :, None], (b, n, n, 1)),
                                np.ones((b, n, n, 1))], axis=-1) * flying[:, None, :, None]
        distance = np.where(flying[:, None, :], np.sqrt(np.square(rel).sum(axis=-1)), np.inf)
        distance[:, np.arange(n), np.arange(n)] = -1.0  # each UAV sorts itself first, then drops out
        order = np.argsort(distance, axis=-1, kind="stable")[..., 1:]
        nearest = np.take_along_axis(block, order[..., None], axis=2)  # (B, N, N − 1, 8)
        return np.clip(nearest.reshape(b * n, self.size), -CLIP, CLIP).astype(np.float32)


class SplitMlpExtractor(nn.Module):
    """SB3's ``MlpExtractor`` with the actor's network reading the first ``actor_inputs`` features
    and the critic's all of them."""

    def __init__(self, feature_dim: int, actor_inputs: int, net_arch: Any, activation_fn: type[nn.Module],
                 device: Any) -> None:
        super().__init__()
        self.actor_inputs = int(actor_inputs)
        self.policy_net = MlpExtractor(self.actor_inputs, net_arch, activation_fn, device).policy_net
        critic = MlpExtractor(feature_dim, net_arch, activation_fn, device)
        self.value_net = critic.value_net
        self.latent_dim_pi, self.latent_dim_vf = critic.latent_dim_pi, critic.latent_dim_vf

    def forward(self, features: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        return self.forward_actor(features), self.forward_critic(features)

    def forward_actor(self, features: th.Tensor) -> th.Tensor:
        return self.policy_net(features[:, :self.actor_inputs])

    def forward_critic(self, features: th.Tensor) -> th.Tensor:
        return self.value_net(features)


class CentralisedCriticPolicy(ActorCriticPolicy):
    """SB3's ``MlpPolicy`` whose actor sees the first ``actor_inputs`` observation values and whose
    critic sees the whole observation (module doc)."""

    def __init__(self, *args: Any, actor_inputs: int, **kwargs: Any) -> None:
        self.actor_inputs = int(actor_inputs)
        super().__init__(*args, **kwargs)

    def _build_mlp_extractor(self) -> None:
        self.mlp_extractor = SplitMlpExtractor(self.features_dim, self.actor_inputs, self.net_arch,
                                               self.activation_fn, self.device)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {**super()._get_constructor_parameters(), "actor_inputs": self.actor_inputs}
