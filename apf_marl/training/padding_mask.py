"""Padding slots out of PPO's loss (``TrainConfig.mask_padding``, a project option).

In the swarm VecEnvs a UAV that has ended keeps its slot until the last UAV of its world ends:
observation 0, reward 0, its action ignored, ``info["padding"] = True``
(:mod:`apf_marl.training.vec_env`).  SB3 has no per-sample mask, so those steps are samples of
PPO's batch like any other.  Their advantages carry no information about the action (it is
ignored), but SB3 normalises the advantages of each minibatch, padding included, and the policy
shares its weights across inputs, so each update also moves the policy's output on every real
state by a gradient that is noise.  With the mask, after the rollout's returns and advantages
are computed, the real samples' advantages are normalised over the rollout (left raw with
``normalize_advantage: false``), the padding samples' are set to 0 and their returns to their
own value estimates: they add nothing to the policy loss and nothing to the value loss, and
PPO's per-minibatch normalisation is turned off (it would shift the zeros).  Each log line
records ``train/padding_fraction``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["mask_padding", "padding_mask_callback"]


def mask_padding(advantages: np.ndarray, returns: np.ndarray, values: np.ndarray, padding: np.ndarray,
                 normalise: bool = True) -> None:
    """In place, on rollout-buffer arrays of shape (n_steps, n_envs): normalise the advantages of
    the real samples (``~padding``) over the rollout (unless ``normalise`` is False,
    ``TrainConfig.normalize_advantage``), and give the padding samples advantage 0 and return = value."""
    real = ~padding
    if normalise and real.sum() > 1:
        a = advantages[real]
        advantages[real] = (a - a.mean()) / (a.std() + 1e-8)
    advantages[padding] = 0.0
    returns[padding] = values[padding]


def padding_mask_callback(normalise: bool = True) -> Any:
    """An SB3 callback that records which samples of each rollout are padding (from the step's
    ``infos``) and applies :func:`mask_padding` to the rollout buffer before the update."""
    from stable_baselines3.common.callbacks import BaseCallback

    class PaddingMask(BaseCallback):
        def _on_rollout_start(self) -> None:
            buffer = self.model.rollout_buffer
            self.padding = np.zeros((buffer.buffer_size, buffer.n_envs), dtype=bool)

        def _on_step(self) -> bool:  # before the step's sample is added at rollout_buffer.pos
            self.padding[self.model.rollout_buffer.pos] = [bool(i.get("padding", False)) for i in self.locals["infos"]]
            return True

        def _on_rollout_end(self) -> None:  # after compute_returns_and_advantage
            buffer = self.model.rollout_buffer
            mask_padding(buffer.advantages, buffer.returns, buffer.values, self.padding, normalise)
            self.logger.record("train/padding_fraction", float(self.padding.mean()))

    return PaddingMask()
