"""Random-field generators: missions and obstacles drawn from the env's seeded generator.

A generator is frozen once published: a changed algorithm or changed defaults get a new
``type`` name (``monte_carlo_5km_v2``, ...) so that benchmark numbers stay comparable.
"""

from __future__ import annotations

import numpy as np

from apf_marl.scenarios.build import build_obstacles
from apf_marl.scenarios.spec import AgentSpec, CylinderSpec, GeneratorSpec, ObstacleSpec, Scenario, UShapeSpec

__all__ = ["generate_field"]

_MAX_TRIES = 200


def _uniform(rng: np.random.Generator, interval: list[float]) -> float:
    return float(rng.uniform(interval[0], interval[1]))


def _monte_carlo_5km_v1(
    scenario: Scenario, g: GeneratorSpec, rng: np.random.Generator
) -> tuple[list[AgentSpec], list[ObstacleSpec]]:
    """Seed 000 §3.5: one UAV crossing a 5 km field of random cylinders and one large U-shape.

    Draw order (frozen): start (x, y, z), goal (x, y, z), the U-shape (centre x, y, width, depth,
    yaw; redrawn until start and goal are ``clearance`` away), the number of cylinders, then each
    cylinder (centre x, y, radius, top; redrawn up to 200 times until it keeps ``clearance`` from
    start, goal and every earlier obstacle, else dropped).
    """
    lo, hi = scenario.bounds.min, scenario.bounds.max
    start = np.array([_uniform(rng, g.start_region), _uniform(rng, g.start_region), _uniform(rng, g.altitude)])
    goal = np.array([_uniform(rng, g.goal_region), _uniform(rng, g.goal_region), _uniform(rng, g.altitude)])
    ends = np.stack([start, goal])
    obstacles: list[ObstacleSpec] = []
    for _ in range(_MAX_TRIES):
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
            obstacles.append(u)
            break
    n_cyl = int(rng.integers(g.n_cylinders[0], g.n_cylinders[1] + 1))
    for _ in range(n_cyl):
        for _ in range(_MAX_TRIES):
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
    agents = [AgentSpec(start=start.tolist(), goal=goal.tolist())]
    return agents, obstacles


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


_GENERATORS = {"monte_carlo_5km_v1": _monte_carlo_5km_v1}


def generate_field(
    scenario: Scenario, rng: np.random.Generator
) -> tuple[list[AgentSpec], list[ObstacleSpec]]:
    """Draw the agents and obstacles of one field of a generated scenario."""
    assert scenario.generator is not None
    return _GENERATORS[scenario.generator.type](scenario, scenario.generator, rng)
