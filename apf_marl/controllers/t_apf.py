"""T-APF: the traditional artificial potential field of Khatib (1986), in 3D.

Seed 002 eqs 1–10: F = F_att + Σ F_rep with F_att = k_att (q_d − q) (eq. 4) and the Khatib
repulsion of every obstacle within ρ0 (eq. 6, summed per eq. 10), applied in 3D from each
obstacle's closest surface point.  Other UAVs repel in the same way within ρ1, from their last
received positions (no latency compensation: the traditional method has none).  The force is
flown with the shared command law of seed 000 step 6 (``forces.force_to_action``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from apf_marl.controllers import forces
from apf_marl.controllers.base import Controller
from apf_marl.controllers.memory import RowMemory
from apf_marl.controllers.params import ApfParams
from apf_marl.controllers.perception import Perception

__all__ = ["TraditionalApf", "TApfParams", "khatib_field"]


@dataclass(frozen=True)
class TApfParams(ApfParams):
    """Seed 000 §3 values (configs/apf_seed000.yaml)."""



def khatib_field(p: Perception, c: ApfParams) -> np.ndarray:
    """Σ Khatib repulsion (seed 002 eqs 6–10) of every sensed obstacle within ρ0 and every
    received neighbor within ρ1, in units of ``length_scale``."""
    clearance, closest = p.obstacles.closest()
    away, _ = forces.unit(-closest)
    f = forces.khatib_repulsion(away, clearance, c.k_rep, c.influence_obstacle, c.length_scale).sum(axis=1)
    if p.nb_position.shape[1]:
        away_nb, dist_nb = forces.unit(-p.nb_position)
        dist_nb = np.where(p.nb_valid, dist_nb, np.inf)
        f = f + forces.khatib_repulsion(away_nb, dist_nb, c.k_rep, c.influence_uav, c.length_scale).sum(axis=1)
    return f


class TraditionalApf(Controller):
    """Khatib's APF (seed 002 eqs 1–10) in 3D; no messages (the message slots stay 0)."""

    name = "t_apf"
    Params = TApfParams

    def forces(self, p: Perception) -> np.ndarray:
        """The resultant force (seed 002 eq. 10) for every agent."""
        c = self.params
        return forces.attraction(p.goal, c.k_att, c.length_scale) + khatib_field(p, c)

    def reset(self, seed: int | None = None) -> None:
        super().reset(seed)
        self.memory = RowMemory(turn=((), np.float64))  # the side of a turn on the spot (turn_memory)

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        p = Perception.from_batch(observations, self.layout, compensate=False)
        rows = self.memory.rows(agents)
        turn = self.memory.arrays["turn"][rows] if self.params.turn_memory else np.zeros(len(agents))
        cmd = forces.force_to_action(
            self.forces(p), p.heading, p.gamma, self.low, self.high, self.gamma_bounds, self.response_time,
            self.params.force_saturation, turn, p.speed, self.speed_gain,
        )
        self.memory.arrays["turn"][rows] = turn
        out = np.zeros((observations.shape[0], self.action_size), dtype=np.float32)
        out[:, :3] = cmd
        return out
