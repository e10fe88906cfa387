"""What the generators share: the field they return, the 5 km field's settings and the helpers
that draw U-shapes, cylinders and corner missions."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from apf_marl.scenarios.build import build_obstacles
from apf_marl.scenarios.spec import (
    AgentSpec, CountRange, CylinderSpec, Interval, ObstacleSpec, Positive, Scenario, Spec, UShapeSpec,
)

MAX_TRIES = 200


class GeneratedField(NamedTuple):
    """One field of a generated scenario: its agents, its obstacles and its category (``"all"``
    for a generator without categories)."""

    agents: list[AgentSpec]
    obstacles: list[ObstacleSpec]
    category: str


class FiveKmField(Spec):
    """The random 5 km field of seed 000 §3.5: cylinders and one large U-shape."""

    n_cylinders: CountRange = [20, 40]
    cylinder_radius: Interval = [50.0, 150.0]
    cylinder_top: Interval = [200.0, 400.0]
    u_width: Interval = [800.0, 1200.0]
    u_depth: Interval = [500.0, 900.0]
    u_thickness: Positive = 40.0
    u_top: Positive = 400.0
    u_region: Interval = [1500.0, 3500.0]
    start_region: Interval = [200.0, 600.0]
    goal_region: Interval = [4400.0, 4800.0]
    altitude: Interval = [80.0, 120.0]
    clearance: Positive = 150.0
    """Minimum clearance of start and goal from every obstacle, and between obstacles, m."""

    @property
    def max_obstacles(self) -> int:
        """The most obstacles a field can hold: the cylinders and one U-shape."""
        return self.n_cylinders[1] + 1



def _uniform(rng: np.random.Generator, interval: list[float]) -> float:
    return float(rng.uniform(interval[0], interval[1]))


def _random_u(g, rng: np.random.Generator, ends: np.ndarray) -> UShapeSpec | None:
    """v1's U-shape: centre x, y, width, depth, yaw drawn until start and goal keep ``clearance``
    (at most 200 draws; none if every draw fails)."""
    for _ in range(MAX_TRIES):
        u = UShapeSpec(
            type="u_shape",
            center=[_uniform(rng, g.u_region), _uniform(rng, g.u_region)],
            width=_uniform(rng, g.u_width),
            depth=_uniform(rng, g.u_depth),
            thickness=g.u_thickness,
            height=[0.0, g.u_top],
            yaw=float(rng.uniform(-np.pi, np.pi)),
        )
        clearance, _ = build_obstacles([u]).signed_distance(ends)
        if clearance.min() >= g.clearance:
            return u
    return None


def _add_cylinders(scenario: Scenario, g, rng: np.random.Generator, n_cyl: int, ends: np.ndarray,
                   obstacles: list[ObstacleSpec]) -> None:
    """v1's cylinders: each (radius, centre x, y, top) redrawn up to 200 times until it keeps
    ``clearance`` from every end point and every earlier obstacle, else dropped."""
    lo, hi = scenario.bounds.min, scenario.bounds.max
    for _ in range(n_cyl):
        for _ in range(MAX_TRIES):
            radius = _uniform(rng, g.cylinder_radius)
            c = CylinderSpec(
                type="cylinder",
                center=[float(rng.uniform(lo[0] + radius, hi[0] - radius)),
                        float(rng.uniform(lo[1] + radius, hi[1] - radius))],
                radius=radius,
                height=[0.0, _uniform(rng, g.cylinder_top)],
            )
            if _keeps_clear(c, ends, obstacles, g.clearance):
                obstacles.append(c)
                break


def _corner_mission(g, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    start = np.array([_uniform(rng, g.start_region), _uniform(rng, g.start_region), _uniform(rng, g.altitude)])
    goal = np.array([_uniform(rng, g.goal_region), _uniform(rng, g.goal_region), _uniform(rng, g.altitude)])
    return start, goal


def _keeps_clear(c: CylinderSpec, ends: np.ndarray, others: list[ObstacleSpec], margin: float) -> bool:
    clearance, _ = build_obstacles([c]).signed_distance(ends)
    if clearance.min() < margin:
        return False
    if not others:
        return True
    # Clearance between the new cylinder and each earlier obstacle, measured at the cylinder axis.
    axis_point = np.array([[c.center[0], c.center[1], 0.5 * (c.height[0] + c.height[1])]])
    to_others, _ = build_obstacles(others).signed_distance(axis_point)
    return bool(to_others.min() - c.radius >= margin)
