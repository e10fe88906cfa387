"""A scenario's formation as the formation controllers read it (``v_formation``, seed 004;
``dynamic_apf``'s consensus option, seed 001): each agent's slot offset and its index."""

from __future__ import annotations

import numpy as np

from apf_marl.scenarios.spec import FormationSpec, Scenario
from apf_marl.world.geometry import rotate_z

__all__ = ["FormationRoles"]


class FormationRoles:
    """``offsets (N, 3)``: each agent's slot in the formation's frame (the leader's is 0), by
    agent index; ``index``: agent name → index in the scenario."""

    def __init__(self, scenario: Scenario, spec: FormationSpec) -> None:
        self.spec = spec
        self.leader = spec.leader
        self.offsets = np.array(spec.offsets(scenario.n_agents))
        self.index = {name: i for i, name in enumerate(scenario.agent_names)}

    def indices(self, agents: list[str]) -> np.ndarray:
        """The scenario index of each of ``agents`` (a name it does not know: its row)."""
        return np.array([self.index.get(a, i) for i, a in enumerate(agents)])

    @staticmethod
    def turned(offsets: np.ndarray, heading: np.ndarray | float) -> np.ndarray:
        """``offsets (..., 3)`` in the world frame of a formation heading ``heading``."""
        return rotate_z(offsets, np.asarray(heading, dtype=float))
