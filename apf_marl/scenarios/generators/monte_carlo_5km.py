"""``monte_carlo_5km_v1`` and ``_v2``: seed 000 §3.5's random 5 km field, one UAV corner to corner
(v2 draws three category axes per field; docs/scenarios.md).  Frozen: a changed algorithm gets a
new type name."""

from __future__ import annotations

import math
from typing import Literal

import numpy as np

from apf_marl.scenarios.generators._common import (
    MAX_TRIES,
    FiveKmField,
    GeneratedField,
    _add_cylinders,
    _corner_mission,
    _keeps_clear,
    _random_u,
    _uniform,
)
from apf_marl.scenarios.spec import AgentSpec, CountRange, CylinderSpec, Interval, ObstacleSpec, Scenario, UShapeSpec

__all__ = ["DENSITY_CATEGORIES", "GOAL_CATEGORIES", "MonteCarlo5kmV1", "MonteCarlo5kmV2", "U_CATEGORIES"]


class MonteCarlo5kmV1(FiveKmField):
    """Frozen: one UAV corner to corner (docs/scenarios.md)."""

    type: Literal["monte_carlo_5km_v1"]


class MonteCarlo5kmV2(FiveKmField):
    """Frozen: v1's field with three category axes drawn per field (docs/scenarios.md)."""

    type: Literal["monte_carlo_5km_v2"]
    n_cylinders_sparse: CountRange = [10, 20]
    n_cylinders_dense: CountRange = [40, 60]
    goal_near_clearance: Interval = [20.0, 60.0]
    """Surface distance of the cylinder placed behind a ``near`` goal, m."""

    @property
    def max_obstacles(self) -> int:
        """The most obstacles a field can hold: the denser draw's cylinders, the cylinder behind a
        ``near`` goal and one U-shape."""
        return max(self.n_cylinders_sparse[1], self.n_cylinders_dense[1]) + 2


def _monte_carlo_5km_v1(scenario: Scenario, g: MonteCarlo5kmV1, rng: np.random.Generator) -> GeneratedField:
    """Seed 000 §3.5: one UAV crossing a 5 km field of random cylinders and one large U-shape.

    Draw order (frozen): start (x, y, z), goal (x, y, z), the U-shape (centre x, y, width, depth,
    yaw; redrawn until start and goal are ``clearance`` away), the number of cylinders, then each
    cylinder (centre x, y, radius, top; redrawn up to 200 times until it keeps ``clearance`` from
    start, goal and every earlier obstacle, else dropped).
    """
    start, goal = _corner_mission(g, rng)
    ends = np.stack([start, goal])
    obstacles: list[ObstacleSpec] = []
    u = _random_u(g, rng, ends)
    if u is not None:
        obstacles.append(u)
    _add_cylinders(scenario, g, rng, int(rng.integers(g.n_cylinders[0], g.n_cylinders[1] + 1)), ends, obstacles)
    return GeneratedField([AgentSpec(start=start.tolist(), goal=goal.tolist())], obstacles, "all")


GOAL_CATEGORIES = ("near", "far")
U_CATEGORIES = ("absent", "present", "facing")
DENSITY_CATEGORIES = ("sparse", "dense")


def _monte_carlo_5km_v2(scenario: Scenario, g: MonteCarlo5kmV2, rng: np.random.Generator) -> GeneratedField:
    """v1's field with three category axes, each drawn uniformly per field (frozen).

    Draw order: the goal axis (``near``: a cylinder's surface ``goal_near_clearance`` from the
    goal; ``far``: every obstacle keeps ``clearance``), the U axis (``absent``; ``present``: v1's
    random U; ``facing``: a U centred on the start–goal line at 40–60 % of the way, its mouth
    facing the start), the density axis (``sparse``: ``n_cylinders_sparse`` cylinders, ``dense``:
    ``n_cylinders_dense``), then start and goal as v1, the U, the goal's cylinder (radius, its
    direction from the goal, surface distance, top; redrawn until it lies inside the bounds and
    keeps ``clearance`` from the start and the U) and the other cylinders as v1.  The category
    is ``goal=…,u=…,density=…`` as placed (a U that could not be placed is ``absent``).
    """
    goal_axis = GOAL_CATEGORIES[int(rng.integers(2))]
    u_axis = U_CATEGORIES[int(rng.integers(3))]
    density = DENSITY_CATEGORIES[int(rng.integers(2))]
    start, goal = _corner_mission(g, rng)
    ends = np.stack([start, goal])
    obstacles: list[ObstacleSpec] = []
    u = None
    if u_axis == "present":
        u = _random_u(g, rng, ends)
    elif u_axis == "facing":
        frac = float(rng.uniform(0.4, 0.6))  # the yaw below from the C library: numpy's arctan2 depends on the CPU
        centre = start[:2] + frac * (goal[:2] - start[:2])
        back = start[:2] - centre
        u = UShapeSpec(
            type="u_shape", center=centre.tolist(), width=_uniform(rng, g.u_width), depth=_uniform(rng, g.u_depth),
            thickness=g.u_thickness, height=[0.0, g.u_top], yaw=math.atan2(float(back[1]), float(back[0])),
        )
    if u is not None:
        obstacles.append(u)
    else:
        u_axis = "absent"
    if goal_axis == "near":
        lo, hi = scenario.bounds.min, scenario.bounds.max
        placed = False
        for _ in range(MAX_TRIES):
            radius = _uniform(rng, g.cylinder_radius)
            angle = float(rng.uniform(-np.pi, np.pi))
            reach = _uniform(rng, g.goal_near_clearance) + radius
            centre = goal[:2] + reach * np.array([np.cos(angle), np.sin(angle)])
            c = CylinderSpec(type="cylinder", center=centre.tolist(), radius=radius,
                             height=[0.0, _uniform(rng, g.cylinder_top)])
            inside = lo[0] + radius <= centre[0] <= hi[0] - radius and lo[1] + radius <= centre[1] <= hi[1] - radius
            if inside and _keeps_clear(c, start[None], obstacles, g.clearance):
                obstacles.append(c)
                placed = True
                break
        if not placed:
            goal_axis = "far"
    n_range = g.n_cylinders_sparse if density == "sparse" else g.n_cylinders_dense
    _add_cylinders(scenario, g, rng, int(rng.integers(n_range[0], n_range[1] + 1)), ends, obstacles)
    agents = [AgentSpec(start=start.tolist(), goal=goal.tolist())]
    return GeneratedField(agents, obstacles, f"goal={goal_axis},u={u_axis},density={density}")


GENERATORS = {MonteCarlo5kmV1: _monte_carlo_5km_v1, MonteCarlo5kmV2: _monte_carlo_5km_v2}
