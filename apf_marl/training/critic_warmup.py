"""A burn-in for the critic: the first agent-steps of a run train the value function only.

Residual Policy Learning (Silver, Allen, Tenenbaum & Kaelbling 2018) starts its residual runs
with such a burn-in, and Ma et al. 2026 ("What makes value learning efficient in residual RL?")
name the problem it answers the critic's cold start: the residual begins as zero, so its base
controller's behaviour is already good, and policy updates driven by an untrained critic's
advantages only move it away from there.  ``TrainConfig.critic_warmup`` (a project option, off by default)
freezes the action distribution's parameters — the policy network, the action head and log σ —
until the run has seen that many agent-steps; the value network trains from the first update.
"""

from __future__ import annotations

from typing import Any

__all__ = ["actor_parameters", "critic_warmup_callback"]


def actor_parameters(policy: Any) -> list[Any]:
    """The parameters of an SB3 ``ActorCriticPolicy``'s action path: ``mlp_extractor.policy_net``,
    ``action_net`` and ``log_std`` (the features extractor has none in this project's policies)."""
    import torch

    params = [*policy.mlp_extractor.policy_net.parameters(), *policy.action_net.parameters()]
    if isinstance(getattr(policy, "log_std", None), torch.nn.Parameter):
        params.append(policy.log_std)
    return params


def critic_warmup_callback(agent_steps: int) -> Any:
    """An SB3 callback that keeps :func:`actor_parameters` frozen (no gradient, so Adam leaves
    them and their moments untouched) for every update before ``agent_steps`` agent-steps."""
    from stable_baselines3.common.callbacks import BaseCallback

    class CriticWarmup(BaseCallback):
        def _freeze(self) -> None:
            frozen = self.model.num_timesteps < agent_steps
            for p in actor_parameters(self.model.policy):
                p.requires_grad_(not frozen)

        def _on_training_start(self) -> None:
            self._freeze()

        def _on_rollout_end(self) -> None:  # the update that follows this rollout
            self._freeze()

        def _on_step(self) -> bool:
            return True

        def _on_training_end(self) -> None:
            for p in actor_parameters(self.model.policy):
                p.requires_grad_(True)

    return CriticWarmup()
