"""Training learned and residual policies with Stable-Baselines3 (the ``rl`` extra).

    >>> from apf_marl.training import TrainConfig, train
    >>> train(TrainConfig(scenario="single_uav_open", timesteps=20_000), "runs/ppo_open")

Parts: :class:`VectorSwarmVecEnv` (a vector env → SB3 VecEnv, one slot per (env, UAV); what
:func:`train` uses), :class:`SwarmVecEnv` (the same over any ParallelEnv factories), :class:`ResidualEnv`
(a bounded correction on a scripted controller), :class:`PolicyFeatures` (the policy's scaled,
heading-frame view of an observation), :mod:`~apf_marl.training.splits` (training seeds
disjoint from evaluation seeds) and :func:`train`.
"""

from apf_marl.training.config import TrainConfig, TrainConfigError
from apf_marl.training.features import PolicyFeatures
from apf_marl.training.residual import ResidualEnv, ResidualGate, residual_command
from apf_marl.training.splits import TRAIN_SEED_BASE, is_train_seed, train_seed

__all__ = [
    "PolicyFeatures",
    "ResidualEnv",
    "ResidualGate",
    "SwarmVecEnv",
    "TRAIN_SEED_BASE",
    "TrainConfig",
    "TrainConfigError",
    "VectorSwarmVecEnv",
    "is_train_seed",
    "make_vec_env",
    "residual_command",
    "train",
    "train_seed",
]


def __getattr__(name: str):  # the SB3-dependent parts import Stable-Baselines3 on first use
    if name == "SwarmVecEnv":
        from apf_marl.training.vec_env import SwarmVecEnv

        return SwarmVecEnv
    if name == "VectorSwarmVecEnv":
        from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

        return VectorSwarmVecEnv
    if name in ("train", "make_vec_env"):
        from apf_marl.training import trainer as module

        return getattr(module, name)
    raise AttributeError(f"module 'apf_marl.training' has no attribute {name!r}")
