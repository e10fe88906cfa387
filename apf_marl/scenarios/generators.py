"""Random-field generators: missions and obstacles drawn from the env's seeded generator.

A generator is frozen once published: a changed algorithm or changed defaults get a new
``type`` name (``monte_carlo_5km_v2``, ...) so that benchmark numbers stay comparable.  Each
returns a :class:`GeneratedField`: the agents, the obstacles and the field's category (``"all"``
for a generator without categories).
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from apf_marl.scenarios.build import build_obstacles
from apf_marl.scenarios.errors import ScenarioError
from apf_marl.scenarios.spec import (
    AgentSpec,
    CylinderSpec,
    MonteCarlo5kmSwarmV1,
    MonteCarlo5kmV1,
    MonteCarlo5kmV2,
    ObstacleSpec,
    Scenario,
    UShapeSpec,
)

__all__ = ["GeneratedField", "generate_field", "GENERATORS"]

_MAX_TRIES = 200


class GeneratedField(NamedTuple):
    agents: list[AgentSpec]
    obstacles: list[ObstacleSpec]
    category: str


def _uniform(rng: np.random.Generator, interval: list[float]) -> float:
    return float(rng.uniform(interval[0], interval[1]))


def _random_u(g, rng: np.random.Generator, ends: np.ndarray) -> UShapeSpec | None:
    """v1's U-shape: centre x, y, width, depth, yaw drawn until start and goal keep ``clearance``
    (at most 200 draws; none if every draw fails)."""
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
            return u
    return None


def _add_cylinders(scenario: Scenario, g, rng: np.random.Generator, n_cyl: int, ends: np.ndarray,
                   obstacles: list[ObstacleSpec]) -> None:
    """v1's cylinders: each (radius, centre x, y, top) redrawn up to 200 times until it keeps
    ``clearance`` from every end point and every earlier obstacle, else dropped."""
    lo, hi = scenario.bounds.min, scenario.bounds.max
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


def _corner_mission(g, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    start = np.array([_uniform(rng, g.start_region), _uniform(rng, g.start_region), _uniform(rng, g.altitude)])
    goal = np.array([_uniform(rng, g.goal_region), _uniform(rng, g.goal_region), _uniform(rng, g.altitude)])
    return start, goal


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
        frac = float(rng.uniform(0.4, 0.6))
        centre = start[:2] + frac * (goal[:2] - start[:2])
        back = start[:2] - centre
        u = UShapeSpec(
            type="u_shape", center=centre.tolist(), width=_uniform(rng, g.u_width), depth=_uniform(rng, g.u_depth),
            thickness=g.u_thickness, height=[0.0, g.u_top], yaw=float(np.arctan2(back[1], back[0])),
        )
    if u is not None:
        obstacles.append(u)
    else:
        u_axis = "absent"
    if goal_axis == "near":
        lo, hi = scenario.bounds.min, scenario.bounds.max
        placed = False
        for _ in range(_MAX_TRIES):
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


def _monte_carlo_5km_swarm_v1(scenario: Scenario, g: MonteCarlo5kmSwarmV1, rng: np.random.Generator) -> GeneratedField:
    """``n_uavs`` UAVs whose straight paths cross near one point, in v1's kind of field (frozen).

    Draw order: the crossing point C (x, y in ``crossing_region``), a base direction θ0; for each
    UAV i, until its ends lie ``clearance`` inside the bounds and ``min_start_separation`` from
    every earlier end (at most 200 draws): its direction θ0 + 2πi/N ± π/(2N), its crossing point
    C + a·u + o·n (a, o in ±``crossing_spread``), its leg length L, start and goal altitudes;
    start = P − L·u, goal = P + L·u.  Then the U-shape and the cylinders as v1, clear of every end.
    """
    lo, hi = np.asarray(scenario.bounds.min), np.asarray(scenario.bounds.max)
    n = g.n_uavs
    centre = np.array([_uniform(rng, g.crossing_region), _uniform(rng, g.crossing_region)])
    base = float(rng.uniform(-np.pi, np.pi))
    ends: list[np.ndarray] = []
    agents: list[AgentSpec] = []
    for i in range(n):
        for _ in range(_MAX_TRIES):
            theta = base + 2 * np.pi * i / n + float(rng.uniform(-np.pi / (2 * n), np.pi / (2 * n)))
            u = np.array([np.cos(theta), np.sin(theta)])
            normal = np.array([-u[1], u[0]])
            cross = centre + _uniform(rng, [-g.crossing_spread, g.crossing_spread]) * u \
                + _uniform(rng, [-g.crossing_spread, g.crossing_spread]) * normal
            leg = _uniform(rng, g.leg_length)
            start = np.array([*(cross - leg * u), _uniform(rng, g.altitude)])
            goal = np.array([*(cross + leg * u), _uniform(rng, g.altitude)])
            pair = np.stack([start, goal])
            inside = bool(((pair[:, :2] >= lo[:2] + g.clearance) & (pair[:, :2] <= hi[:2] - g.clearance)).all())
            apart = not ends or bool(
                np.linalg.norm(np.stack(ends)[None, :, :] - pair[:, None, :], axis=-1).min() >= g.min_start_separation
            )
            if inside and apart:
                ends.extend(pair)
                agents.append(AgentSpec(start=start.tolist(), goal=goal.tolist()))
                break
        else:
            raise ScenarioError(
                f"generator {g.type}: could not place UAV {i} of n_uavs={n} with its ends "
                f"min_start_separation={g.min_start_separation} m apart inside the bounds; "
                "lower n_uavs or min_start_separation, or widen leg_length"
            )
    all_ends = np.stack(ends)
    obstacles: list[ObstacleSpec] = []
    u_shape = _random_u(g, rng, all_ends)
    if u_shape is not None:
        obstacles.append(u_shape)
    _add_cylinders(scenario, g, rng, int(rng.integers(g.n_cylinders[0], g.n_cylinders[1] + 1)), all_ends, obstacles)
    return GeneratedField(agents, obstacles, "all")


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


GENERATORS: dict[str, Callable[..., GeneratedField]] = {
    "monte_carlo_5km_v1": _monte_carlo_5km_v1,
    "monte_carlo_5km_v2": _monte_carlo_5km_v2,
    "monte_carlo_5km_swarm_v1": _monte_carlo_5km_swarm_v1,
}
"""Generator ``type`` → its function (a new generator is one function and one spec class)."""


def generate_field(scenario: Scenario, rng: np.random.Generator) -> GeneratedField:
    """Draw the agents, obstacles and category of one field of a generated scenario."""
    assert scenario.generator is not None
    return GENERATORS[scenario.generator.type](scenario, scenario.generator, rng)
