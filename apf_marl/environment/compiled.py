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
from apf_marl.world.compiled import maximum, minimum, neighbor_block, obstacle_block

__all__ = ["RewardWeights", "observations", "reward_weights", "step_outcome"]


@njit
def observations(position, velocity, speed, heading, gamma, goal, goal_velocity, k, ring, pair_step, live_until,
                 latest, history, now_step, max_age_steps, dt, m, has_obstacles, clearance, sensing_range, descriptor,
                 low, high):
    """``(N, size)`` float32 observations, as :meth:`ObservationLayout.encode` builds them,
    clipped into ``[low, high]`` (float32 ``(size,)``; empty: no clip) as ``np.clip`` does."""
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
        block = neighbor_block(ring, pair_step, live_until, latest, history, now_step, max_age_steps, dt, position,
                               k)
        for i in range(n):
            for s in range(k):
                for f in range(payload):
                    out[i, NEIGHBORS_START + s * payload + f] = block[i, s, f]
    if m and has_obstacles:
        block = obstacle_block(clearance, sensing_range, descriptor, position, m)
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


def reward_weights(spec: Any) -> tuple:
    """A :class:`RewardWeights` of a ``RewardSpec``, as the plain tuple a kernel takes (read by
    the field names, which ``tests/test_compiled.py`` holds equal to ``RewardSpec``'s)."""
    return tuple(float(getattr(spec, name)) for name in RewardWeights._fields)


@njit
def step_outcome(goal, position, separation, clearance, d_prev, action, reached, failed, progress_scale,
                 safe_distance, weights):
    """Goal distances, each UAV's nearest separation (``separation``, the world's: to UAVs active
    before the step) and the rewards of :meth:`UavSwarmEnv.step` (``clearance (N, M)``, the
    world's; ``weights``: :class:`RewardWeights`): ``(d_now, min_separation, rewards)``."""
    w = RewardWeights(*weights)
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
                      + w.separation * (1.0 if sep < safe_distance else 0.0)
                      + w.clearance * (1.0 if nearest < safe_distance else 0.0) + w.control * effort)
    return d_now, min_sep, rewards
