"""Compiled own, neighbour, obstacle and bounds blocks of :class:`~apf_marl.training.features.PolicyFeatures`.

It mirrors the numpy reference operation for operation, one UAV and slot at a time, so the
values are bit-identical (``tests/test_compiled.py`` checks them on random observations; sine,
cosine and the C library's tanh are the same functions either way, apf_marl._libm; a nan input
gives nan either way, with its sign bit unspecified). A flown or
trained policy transforms a few UAVs a step, where numpy's per-call overhead, not the
arithmetic, set the cost (``benchmarks/learned_policy_step.py``). The surface block, the base
command of residual RL, the clip and the cast to float32 stay with the reference.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from apf_marl import slots as S
from apf_marl._jit import njit
from apf_marl.world.compiled import maximum, minimum

__all__ = ["FeatureQuery", "policy_features"]


class FeatureQuery(NamedTuple):
    """What :func:`policy_features` reads: ``(N, D)`` float64 observations and the transform's
    constants (features.py)."""

    obs: np.ndarray
    reach: float
    v_min: float
    span: float  # max(v_max − v_min, 1e-9)
    v_max: float
    gamma_scale: float  # max(γ_max, 1e-9)
    n_neighbors: int  # the layout's neighbour slots K
    neighbor_slot: int  # the layout's values per neighbour slot, 8 + m
    message_size: int
    fed_neighbors: int  # the slots fed to the policy (≥ K; the rest are zeros)
    n_obstacles: int
    bounds: bool
    low: np.ndarray  # (3,)
    high: np.ndarray  # (3,)
    size: int  # the values written: 8 + fed_neighbors·(8 + m) + M·17 (+ 10 with bounds)


OBSTACLE_FEATURES = 17
"""Per obstacle slot: type (3), centre (3), size (3), thickness, cos and sin of the relative yaw,
velocity (3), clearance, valid."""


@njit
def policy_features(q):
    """The blocks of :class:`PolicyFeatures` before the surface block, ``(N, q.size)`` float64
    (``q``: :class:`FeatureQuery` as a plain tuple)."""
    (obs, reach, v_min, span, v_max, gamma_scale, k_slots, nb_size, m, fed, n_ob, bounds, low, high, size) = q
    n = obs.shape[0]
    out = np.zeros((n, size))
    age, valid_at = S.NB_MESSAGE + m, S.NB_MESSAGE + m + 1
    ob_start = S.NEIGHBORS_START + k_slots * nb_size
    for i in range(n):
        o = obs[i]
        heading = o[S.HEADING]
        c, s = math.cos(heading), math.sin(heading)
        dist = o[S.GOAL_DISTANCE]
        d = maximum(dist, 1e-9)
        ux, uy, uz = o[S.GOAL_VECTOR] / d, o[S.GOAL_VECTOR + 1] / d, o[S.GOAL_VECTOR + 2] / d
        out[i, 0] = c * ux + s * uy
        out[i, 1] = -s * ux + c * uy
        out[i, 2] = uz
        out[i, 3] = math.tanh(dist / reach)
        out[i, 4] = minimum(dist, reach) / reach
        out[i, 5] = 2.0 * (o[S.SPEED] - v_min) / span - 1.0
        out[i, 6] = o[S.GAMMA] / gamma_scale
        out[i, 7] = o[S.VELOCITY + 2] / v_max
        col = 8
        for k in range(k_slots):
            b = S.NEIGHBORS_START + k * nb_size
            v = o[b + valid_at]
            px, py, pz = o[b + S.NB_POSITION], o[b + S.NB_POSITION + 1], o[b + S.NB_POSITION + 2]
            vx, vy, vz = o[b + S.NB_VELOCITY], o[b + S.NB_VELOCITY + 1], o[b + S.NB_VELOCITY + 2]
            out[i, col] = (c * px + s * py) / reach * v
            out[i, col + 1] = (-s * px + c * py) / reach * v
            out[i, col + 2] = pz / reach * v
            out[i, col + 3] = (c * vx + s * vy) / v_max * v
            out[i, col + 4] = (-s * vx + c * vy) / v_max * v
            out[i, col + 5] = vz / v_max * v
            for j in range(m):
                out[i, col + 6 + j] = o[b + S.NB_MESSAGE + j] * v
            out[i, col + 6 + m] = o[b + age] * v
            out[i, col + 7 + m] = v * v
            col += nb_size
        col += (fed - k_slots) * nb_size  # slots beyond the layout's stay 0
        for k in range(n_ob):
            b = ob_start + k * S.OBSTACLE_SLOT_SIZE
            v = o[b + S.OB_VALID]
            for j in range(3):
                out[i, col + j] = o[b + S.OB_TYPE + j] * v
            px, py, pz = o[b + S.OB_CENTER], o[b + S.OB_CENTER + 1], o[b + S.OB_CENTER + 2]
            out[i, col + 3] = (c * px + s * py) / reach * v
            out[i, col + 4] = (-s * px + c * py) / reach * v
            out[i, col + 5] = pz / reach * v
            for j in range(3):
                out[i, col + 6 + j] = o[b + S.OB_DIMENSIONS + j] / reach * v
            out[i, col + 9] = o[b + S.OB_THICKNESS] / reach * v
            rel_yaw = o[b + S.OB_YAW] - heading
            out[i, col + 10] = math.cos(rel_yaw) * v
            out[i, col + 11] = math.sin(rel_yaw) * v
            vx, vy, vz = o[b + S.OB_VELOCITY], o[b + S.OB_VELOCITY + 1], o[b + S.OB_VELOCITY + 2]
            out[i, col + 12] = (c * vx + s * vy) / v_max * v
            out[i, col + 13] = (-s * vx + c * vy) / v_max * v
            out[i, col + 14] = vz / v_max * v
            out[i, col + 15] = o[b + S.OB_CLEARANCE] / reach * v
            out[i, col + 16] = v * v
            col += OBSTACLE_FEATURES
        if bounds:
            x, y, z = o[S.POSITION], o[S.POSITION + 1], o[S.POSITION + 2]
            gaps = (x - low[0], high[0] - x, y - low[1], high[1] - y)
            toward = ((-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0))  # world direction to each wall
            for w in range(4):
                near = 1.0 - minimum(maximum(gaps[w], 0.0), reach) / reach
                tx, ty = toward[w][0] * near, toward[w][1] * near
                out[i, col] = c * tx + s * ty
                out[i, col + 1] = -s * tx + c * ty
                col += 2
            out[i, col] = minimum(maximum(z - low[2], 0.0), reach) / reach
            out[i, col + 1] = minimum(maximum(high[2] - z, 0.0), reach) / reach
    return out
