"""RL adapters over the world: the PettingZoo ParallelEnv, observation encoding, rewards."""

from apf_marl.env.observation import ObservationLayout, decode
from apf_marl.env.parallel import UavSwarmEnv

__all__ = ["ObservationLayout", "UavSwarmEnv", "decode"]
