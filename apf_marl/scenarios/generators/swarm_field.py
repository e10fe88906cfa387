"""``swarm_field_v1``: a large swarm — ``n_uavs`` UAVs with random missions across a field of
cylinders, boxes and U-shapes, a share of them moving (docs/scenarios.md, ``swarm_1000``).
Frozen: a changed algorithm gets a new type name."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from apf_marl.scenarios.build import build_obstacles
from apf_marl.scenarios.errors import ScenarioError
from apf_marl.scenarios.generators._common import MAX_TRIES, GeneratedField, _uniform
from apf_marl.scenarios.spec import (
    AgentSpec, BoxSpec, CountRange, CylinderSpec, Interval, NonNegative, ObstacleSpec, Positive, Scenario, Spec,
    UShapeSpec,
)

__all__ = ["SwarmFieldV1"]


class SwarmFieldV1(Spec):
    """Frozen: ``n_obstacles`` obstacles (cylinders, boxes and U-shapes in turn), each moving at
    a constant velocity with probability ``moving_fraction``; then ``n_uavs`` missions, start and
    goal uniform in the field, at least ``min_leg`` apart, ``clearance`` from every obstacle,
    starts ``min_start_separation`` apart."""

    type: Literal["swarm_field_v1"]
    n_uavs: Annotated[int, Field(ge=1, le=10_000)] = 1000
    n_obstacles: CountRange = [300, 300]
    cylinder_radius: Interval = [30.0, 80.0]
    box_size: Interval = [40.0, 120.0]
    """Side lengths of a box's footprint, m."""
    u_width: Interval = [100.0, 200.0]
    u_depth: Interval = [80.0, 150.0]
    u_thickness: Positive = 10.0
    obstacle_top: Interval = [250.0, 400.0]
    moving_fraction: Annotated[float, Field(ge=0, le=1)] = 1 / 3
    obstacle_speed: NonNegative = 3.0
    """A moving obstacle's velocity: each horizontal component uniform in ±this, m/s."""
    altitude: Interval = [80.0, 200.0]
    min_leg: Positive = 2000.0
    clearance: Positive = 50.0
    min_start_separation: Positive = 20.0
    margin: Positive = 100.0
    """Obstacle centres, starts and goals stay this far inside the field's sides, m."""

    @property
    def max_obstacles(self) -> int:
        return self.n_obstacles[1]


def _obstacle(g: SwarmFieldV1, kind: int, x: float, y: float, rng: np.random.Generator) -> ObstacleSpec:
    top = _uniform(rng, g.obstacle_top)
    yaw = float(rng.uniform(-np.pi, np.pi))
    vx, vy = float(rng.uniform(-g.obstacle_speed, g.obstacle_speed)), float(rng.uniform(-g.obstacle_speed,
                                                                                          g.obstacle_speed))
    velocity = [vx, vy, 0.0] if rng.random() < g.moving_fraction else [0.0, 0.0, 0.0]
    if kind == 0:
        return CylinderSpec(type="cylinder", center=[x, y], radius=_uniform(rng, g.cylinder_radius),
                            height=[0.0, top], velocity=velocity)
    if kind == 1:
        size = [_uniform(rng, g.box_size), _uniform(rng, g.box_size), top]
        return BoxSpec(type="box", center=[x, y, top / 2], size=size, yaw=yaw, velocity=velocity)
    return UShapeSpec(type="u_shape", center=[x, y], width=_uniform(rng, g.u_width), depth=_uniform(rng, g.u_depth),
                      thickness=g.u_thickness, height=[0.0, top], yaw=yaw, velocity=velocity)


def _swarm_field_v1(scenario: Scenario, g: SwarmFieldV1, rng: np.random.Generator) -> GeneratedField:
    """Draw order: per obstacle its centre (x, y), then its top, yaw, velocity components, the
    moving draw and its size; then per UAV, at most 200 times each, its start (x, y, altitude) and
    goal (x, y, altitude) until both keep the clearances."""
    lo, hi = np.asarray(scenario.bounds.min), np.asarray(scenario.bounds.max)
    if np.any(hi[:2] - lo[:2] <= 2 * g.margin):
        raise ScenarioError(f"generator {g.type}: margin ({g.margin} m) leaves no room in the field")
    obstacles: list[ObstacleSpec] = []
    for k in range(int(rng.integers(g.n_obstacles[0], g.n_obstacles[1] + 1))):
        x, y = (float(rng.uniform(lo[d] + g.margin, hi[d] - g.margin)) for d in range(2))
        obstacles.append(_obstacle(g, k % 3, x, y, rng))
    field = build_obstacles(obstacles)
    starts = np.zeros((0, 3))
    agents: list[AgentSpec] = []
    for i in range(g.n_uavs):
        for _ in range(MAX_TRIES):
            ends = np.array([[rng.uniform(lo[0] + g.margin, hi[0] - g.margin),
                              rng.uniform(lo[1] + g.margin, hi[1] - g.margin), _uniform(rng, g.altitude)]
                             for _ in range(2)])
            if np.linalg.norm(ends[1, :2] - ends[0, :2]) < g.min_leg:
                continue
            if field.n and field.signed_distance(ends)[0].min() < g.clearance:
                continue
            if len(starts) and np.sqrt(((starts - ends[0]) ** 2).sum(axis=1)).min() < g.min_start_separation:
                continue
            starts = np.vstack([starts, ends[:1]])
            agents.append(AgentSpec(start=ends[0].tolist(), goal=ends[1].tolist()))
            break
        else:
            raise ScenarioError(f"generator {g.type}: could not place UAV {i}'s mission in {MAX_TRIES} draws; lower "
                                "n_uavs, n_obstacles or min_leg")
    return GeneratedField(agents, obstacles, "all")


GENERATORS = {SwarmFieldV1: _swarm_field_v1}
