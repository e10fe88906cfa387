"""``seed001_moving_target_v1``: seed 001's dynamic scene — UAVs that capture one moving target
among randomly moving cylinders (docs/scenarios.md).  Frozen: a changed algorithm gets a new
type name."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from apf_marl.scenarios.errors import ScenarioError
from apf_marl.scenarios.generators._common import MAX_TRIES, GeneratedField, _uniform
from apf_marl.scenarios.spec import (
    AgentSpec, CountRange, CylinderSpec, Interval, ObstacleSpec, Positive, RandomWalkMotion, Scenario, Spec,
    WaypointMotion,
)

__all__ = ["Seed001MovingTargetV1"]


class Seed001MovingTargetV1(Spec):
    """Frozen: ``n_uavs`` UAVs from the west edge, one target on a random waypoint path in the
    east, ``n_obstacles`` random-walking cylinders between them (seed 001 §4: 4 UAVs, 3 obstacles
    at 1 m/s, a target at 2 m/s, 10 km × 10 km; sizes and regions ours)."""

    type: Literal["seed001_moving_target_v1"]
    n_uavs: Annotated[int, Field(ge=1, le=64)] = 4
    n_obstacles: CountRange = [3, 3]
    obstacle_radius: Interval = [150.0, 300.0]
    obstacle_speed: Positive = 1.0
    obstacle_turn_sigma: Annotated[float, Field(ge=0, le=10.0)] = 0.05
    obstacle_region: Interval = [3000.0, 7000.0]
    """x and y of the obstacles' initial centres, m."""
    target_speed: Positive = 2.0
    target_region: Interval = [6500.0, 9000.0]
    """x and y of the target's start and of its waypoints, m."""
    target_waypoints: Annotated[int, Field(ge=1, le=100)] = 4
    start_x: Interval = [500.0, 1000.0]
    start_y: Interval = [2500.0, 7500.0]
    altitude: Interval = [100.0, 100.0]
    clearance: Positive = 400.0
    """Obstacles start at least this far from every start, from the target and from each other, m."""
    min_start_separation: Positive = 200.0
    formation_goals: bool = False
    """With the scenario's ``formation``: each follower's goal is the target shifted by its slot
    (east frame), moving with it; the leader's is the target (seed 001 §4's formation)."""

    @property
    def max_obstacles(self) -> int:
        return self.n_obstacles[1]


def _seed001_moving_target_v1(scenario: Scenario, g: Seed001MovingTargetV1, rng: np.random.Generator) -> GeneratedField:
    """Draw order: the target's start and waypoints (``target_region``), the UAVs' starts (west,
    ``min_start_separation`` apart, at most 200 draws each), then the cylinders (``clearance`` from
    starts, target and each other, at most 200 draws each).  Every UAV's goal is the target: its
    start and its waypoint path at ``target_speed``, looping (``formation_goals``: shifted by each
    follower's slot, drawn from no stream).  The cylinders random-walk at
    ``obstacle_speed`` (their headings are drawn at reset from the env's motion stream)."""
    z = _uniform(rng, g.altitude)
    target = np.array([_uniform(rng, g.target_region), _uniform(rng, g.target_region), z])
    points = [[_uniform(rng, g.target_region), _uniform(rng, g.target_region), z] for _ in range(g.target_waypoints)]
    motion = WaypointMotion(type="waypoints", points=points, speed=g.target_speed, loop=True)
    starts: list[np.ndarray] = []
    for i in range(g.n_uavs):
        for _ in range(MAX_TRIES):
            s = np.array([_uniform(rng, g.start_x), _uniform(rng, g.start_y), _uniform(rng, g.altitude)])
            if all(np.linalg.norm(s - o) >= g.min_start_separation for o in starts):
                starts.append(s)
                break
        else:
            raise ScenarioError(f"generator {g.type}: could not place UAV {i} {g.min_start_separation} m from the "
                                "others; lower n_uavs or min_start_separation, or widen start_x / start_y")
    offsets = np.zeros((g.n_uavs, 3))
    if g.formation_goals:
        if scenario.formation is None:
            raise ScenarioError(f"generator {g.type}: formation_goals needs the scenario's formation section")
        offsets = np.array(scenario.formation.offsets(g.n_uavs))
    agents = [AgentSpec(start=s.tolist(), goal=(target + o).tolist(), goal_motion=motion if not o.any() else
                        WaypointMotion(type="waypoints", points=(np.array(points) + o).tolist(),
                                       speed=g.target_speed, loop=True))
              for s, o in zip(starts, offsets)]
    keep_away = [p[:2] for p in starts] + [target[:2]] + [np.array(p[:2]) for p in points]
    obstacles: list[ObstacleSpec] = []
    placed: list[tuple[np.ndarray, float]] = []
    for _ in range(int(rng.integers(g.n_obstacles[0], g.n_obstacles[1] + 1))):
        for _ in range(MAX_TRIES):
            c = np.array([_uniform(rng, g.obstacle_region), _uniform(rng, g.obstacle_region)])
            r = _uniform(rng, g.obstacle_radius)
            clear = all(np.linalg.norm(c - p) - r >= g.clearance for p in keep_away)
            apart = all(np.linalg.norm(c - q) - r - rq >= g.clearance for q, rq in placed)
            if clear and apart:
                placed.append((c, r))
                obstacles.append(CylinderSpec(
                    type="cylinder", center=c.tolist(), radius=r, height=[0.0, float(scenario.bounds.max[2])],
                    motion=RandomWalkMotion(type="random_walk", speed=g.obstacle_speed,
                                            turn_sigma=g.obstacle_turn_sigma)))
                break
    return GeneratedField(agents, obstacles, "all")


GENERATORS = {Seed001MovingTargetV1: _seed001_moving_target_v1}
