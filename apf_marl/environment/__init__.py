"""RL adapters over the world: the PettingZoo ParallelEnv, observation encoding, rewards."""

from apf_marl.environment.observation import ObservationLayout, decode
from apf_marl.environment.parallel import UavSwarmEnv
from apf_marl.environment.single import SingleUavEnv

__all__ = ["ObservationLayout", "SingleUavEnv", "UavSwarmEnv", "decode"]
