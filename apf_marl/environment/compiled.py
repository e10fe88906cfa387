"""Compiled kernels of the env's per-step work (used when :data:`apf_marl._jit.ENABLED`).

:func:`observations` is :meth:`ObservationLayout.encode` whole and :func:`step_outcome` the
goal distances, separations and rewards of :meth:`UavSwarmEnv.step`
(:func:`apf_marl.environment.rewards.step_rewards`).  Each mirrors its numpy reference
operation for operation (see :mod:`apf_marl.world.compiled`); ``tests/test_compiled.py`` checks
that the results are bit-identical.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from apf_marl._jit import njit
from apf_marl.slots import (
    GAMMA, GOAL_DISTANCE, GOAL_VECTOR, GOAL_VELOCITY, HEADING, NEIGHBORS_START, OBSTACLE_SLOT_SIZE, POSITION, SPEED,
    VELOCITY,
)
from apf_marl.world.angles import wrap_angle_scalar
from apf_marl.world.compiled import maximum, minimum, neighbor_block, obstacle_block

__all__ = ["ChargeZones", "LinkView", "ObstacleView", "OwnState", "RewardWeights", "SlotSettings", "charge_zones",
           "observations", "reward_weights", "step_outcome"]


class OwnState(NamedTuple):
    """The UAVs' own block of the observation (``World``'s arrays)."""

    position: np.ndarray
    velocity: np.ndarray
    speed: np.ndarray
    heading: np.ndarray
    gamma: np.ndarray
    goal: np.ndarray
    goal_velocity: np.ndarray


class LinkView(NamedTuple):
    """What the neighbor slots read of the ``DataLink`` at step ``now_step``
    (:func:`apf_marl.world.compiled.neighbor_block`)."""

    ring: np.ndarray
    pair_step: np.ndarray
    live_until: np.ndarray
    latest: int
    history: int
    now_step: int
    max_age_steps: int
    dt: float


class SlotSettings(NamedTuple):
    """The layout's slot counts, the sensing range and the clip bounds (float32 ``(size,)``;
    empty: no clip) of :class:`~apf_marl.environment.observation.ObservationLayout`."""

    n_neighbors: int
    n_obstacles: int
    sensing_range: float
    low: np.ndarray
    high: np.ndarray


class ObstacleView(NamedTuple):
    """The world's clearances ``(N, M)`` and obstacle descriptors (``ObstacleSet.descriptor``)."""

    present: bool
    clearance: np.ndarray
    descriptor: np.ndarray


@njit
def observations(own, link, slots, obstacles):
    """``(N, size)`` float32 observations, as :meth:`ObservationLayout.encode` builds them,
    clipped into ``[slots.low, slots.high]`` as ``np.clip`` does; ``own`` an :class:`OwnState`,
    ``link`` a :class:`LinkView`, ``slots`` a :class:`SlotSettings`, ``obstacles`` an
    :class:`ObstacleView`."""
    position, velocity, speed, heading, gamma = own.position, own.velocity, own.speed, own.heading, own.gamma
    goal, goal_velocity = own.goal, own.goal_velocity
    ring = link.ring
    k, m, low, high = slots.n_neighbors, slots.n_obstacles, slots.low, slots.high
    n = position.shape[0]
    payload = ring.shape[2] + 2
    size = NEIGHBORS_START + k * payload + m * OBSTACLE_SLOT_SIZE
    out = np.zeros((n, size), dtype=np.float32)
    for i in range(n):
        gx, gy, gz = goal[i, 0] - position[i, 0], goal[i, 1] - position[i, 1], goal[i, 2] - position[i, 2]
        for c in range(3):
            out[i, POSITION + c] = position[i, c]
            out[i, VELOCITY + c] = velocity[i, c]
        out[i, SPEED], out[i, HEADING], out[i, GAMMA] = speed[i], heading[i], gamma[i]
        out[i, GOAL_VECTOR], out[i, GOAL_VECTOR + 1], out[i, GOAL_VECTOR + 2] = gx, gy, gz
        out[i, GOAL_DISTANCE] = math.sqrt(gx * gx + gy * gy + gz * gz)
        for c in range(3):
            out[i, GOAL_VELOCITY + c] = goal_velocity[i, c]
    if k:
        block = neighbor_block(ring, link.pair_step, link.live_until, link.latest, link.history, link.now_step,
                               link.max_age_steps, link.dt, position, k)
        for i in range(n):
            for s in range(k):
                for f in range(payload):
                    out[i, NEIGHBORS_START + s * payload + f] = block[i, s, f]
    if m and obstacles.present:
        block = obstacle_block(obstacles.clearance, slots.sensing_range, obstacles.descriptor, position, m)
        start = NEIGHBORS_START + k * payload
        for i in range(n):
            for s in range(m):
                for f in range(OBSTACLE_SLOT_SIZE):
                    out[i, start + s * OBSTACLE_SLOT_SIZE + f] = block[i, s, f]
    if low.shape[0]:
        for i in range(n):
            for f in range(size):
                v = out[i, f]  # float32 against float32 bounds, nan kept: np.clip's result
                if v < low[f]:
                    out[i, f] = low[f]
                elif v > high[f]:
                    out[i, f] = high[f]
    return out


class RewardWeights(NamedTuple):
    """A scenario's ``rewards`` weights as :func:`step_outcome` reads them (``RewardSpec``)."""

    progress: float
    goal: float
    collision: float
    separation: float
    clearance: float
    control: float
    time: float
    heading: float
    intrusion: float
    overspeed: float


class ChargeZones(NamedTuple):
    """The distances a step is charged within, m, as :func:`step_outcome` reads them:
    ``safe_distance`` (L_safe, ``intrusion``'s) and ``buffer`` (``separation``'s and ``clearance``'s),
    and what ``overspeed`` reads: ``turn_rate`` ω_max, rad/s (the smaller magnitude of
    ``uav.turn_rate``'s bounds, 0 when the range does not hold both signs) and ``speed_max`` v_max, m/s."""

    safe_distance: float
    buffer: float
    turn_rate: float
    speed_max: float


def reward_weights(spec: Any) -> tuple:
    """A :class:`RewardWeights` of a ``RewardSpec``, as the plain tuple a kernel takes (read by
    the field names, which ``tests/test_compiled.py`` holds equal to ``RewardSpec``'s weights)."""
    return tuple(float(getattr(spec, name)) for name in RewardWeights._fields)


def charge_zones(scenario: Any) -> tuple:
    """A :class:`ChargeZones` of a ``Scenario`` (``rewards.buffer``, or L_safe when it is unset),
    as the plain tuple a kernel takes."""
    uav = scenario.uav
    safe = float(uav.safe_distance)
    buffer = scenario.rewards.buffer
    turn_rate = max(min(-float(uav.turn_rate[0]), float(uav.turn_rate[1])), 0.0)  # a one-sided range: 0
    return (safe, safe if buffer is None else float(buffer), turn_rate, float(uav.speed[1]))


@njit
def overspeed(speed, nearest, zones):
    """The ``overspeed`` charge's quantity for one UAV: max(0, v − ω_max·(d − L_safe)) / v_max, the
    airspeed beyond that whose turn radius v/ω_max fits in the clearance d − L_safe left outside
    the safety distance (``zones``: :class:`ChargeZones`)."""
    z = ChargeZones(*zones)
    if nearest == np.inf:  # no obstacle: never charged (and no 0·inf with ω_max = 0)
        return 0.0
    room = maximum(nearest - z.safe_distance, 0.0)
    return maximum(speed - z.turn_rate * room, 0.0) / z.speed_max


@njit
def step_outcome(goal, position, separation, clearance, d_prev, action, reached, failed, progress_scale,
                 zones, weights, heading_before, heading, speed):
    """Goal distances, each UAV's nearest separation (``separation``, the world's: to UAVs active
    before the step) and the rewards of :meth:`UavSwarmEnv.step` (``clearance (N, M)``, the
    world's; ``zones``: :class:`ChargeZones`; ``weights``: :class:`RewardWeights`; the headings
    before and after the step; the airspeeds after it): ``(d_now, min_separation, rewards)``."""
    w = RewardWeights(*weights)
    z = ChargeZones(*zones)
    n = position.shape[0]
    d_now = np.empty(n)
    min_sep = np.empty(n)
    rewards = np.empty(n)
    for i in range(n):
        gx, gy, gz = goal[i, 0] - position[i, 0], goal[i, 1] - position[i, 1], goal[i, 2] - position[i, 2]
        d_now[i] = math.sqrt(gx * gx + gy * gy + gz * gz)
        sep = separation[i]
        min_sep[i] = sep
        a_turn = minimum(maximum(action[i, 1], -1.0), 1.0)
        a_climb = minimum(maximum(action[i, 2], -1.0), 1.0)
        effort = (0.0 + a_turn * a_turn + a_climb * a_climb) / 2
        progress = (d_prev[i] - d_now[i]) / progress_scale
        nearest = np.inf
        for k in range(clearance.shape[1]):
            nearest = minimum(nearest, clearance[i, k])
        rewards[i] = (w.progress * progress + w.goal * (1.0 if reached[i] else 0.0)
                      + w.collision * (1.0 if failed[i] else 0.0)
                      + w.separation * (1.0 if sep < z.buffer else 0.0)
                      + w.clearance * (1.0 if nearest < z.buffer else 0.0)
                      + w.intrusion * (1.0 if sep < z.safe_distance or nearest < z.safe_distance else 0.0)
                      + w.control * effort
                      + w.time + w.heading * abs(wrap_angle_scalar(heading[i] - heading_before[i]))
                      + w.overspeed * overspeed(speed[i], nearest, zones))
    return d_now, min_sep, rewards
