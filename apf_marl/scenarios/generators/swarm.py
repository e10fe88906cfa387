"""``monte_carlo_5km_swarm_v1``: ``n_uavs`` UAVs whose straight paths cross near one point of seed
000's 5 km field (docs/scenarios.md).  Frozen: a changed algorithm gets a new type name."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from apf_marl.scenarios.errors import ScenarioError
from apf_marl.scenarios.generators._common import (
    MAX_TRIES,
    FiveKmField,
    GeneratedField,
    _add_cylinders,
    _random_u,
    _uniform,
)
from apf_marl.scenarios.spec import AgentSpec, Interval, NonNegative, ObstacleSpec, Positive, Scenario

__all__ = ["MonteCarlo5kmSwarmV1"]


class MonteCarlo5kmSwarmV1(FiveKmField):
    """Frozen: ``n_uavs`` UAVs whose straight paths cross near the field's centre."""

    type: Literal["monte_carlo_5km_swarm_v1"]
    n_uavs: Annotated[int, Field(ge=1, le=256)] = 8
    """Number of UAVs."""
    crossing_region: Interval = [2200.0, 2800.0]
    """x and y of the common crossing point, m."""
    crossing_spread: NonNegative = 200.0
    """Each UAV's line passes within this distance of the crossing point, m."""
    leg_length: Interval = [1700.0, 2100.0]
    """Distance from start (and goal) to the UAV's crossing point, m."""
    min_start_separation: Positive = 100.0
    """Starts (and goals) at least this far apart, m."""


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
        for _ in range(MAX_TRIES):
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


GENERATORS = {MonteCarlo5kmSwarmV1: _monte_carlo_5km_swarm_v1}
