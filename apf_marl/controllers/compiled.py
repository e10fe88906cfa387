"""Compiled kernels of the controllers' obstacle queries (used when :data:`apf_marl._jit.ENABLED`).

They mirror :meth:`apf_marl.controllers.perception.SlotGeometry.distance` and ``closest``
operation for operation (see :mod:`apf_marl.world.compiled`); ``tests/test_compiled.py`` checks
that the results are bit-identical.  Offsets are formed as in the reference: a box is queried at
``(p − slot centre) − box offset``.
"""

from __future__ import annotations

import numpy as np

from apf_marl._jit import njit
from apf_marl.world.compiled import box_closest, box_distance, cylinder_closest, cylinder_distance, minimum

__all__ = ["perceive", "slot_closest", "slot_distance"]


@njit
def slot_distance(points, center, cyl_radius, half_height, is_cyl, valid, box_used, box_offset, box_half,
                  box_cos, box_sin):
    """Signed distance from ``points (N, S, 3)`` (agent-relative) to each agent's slots: ``(N, S, M)``."""
    n, n_pts, m = points.shape[0], points.shape[1], valid.shape[1]
    out = np.empty((n, n_pts, m))
    for i in range(n):
        for k in range(m):
            if not valid[i, k]:
                out[i, :, k] = np.inf
                continue
            cx, cy, cz = center[i, k, 0], center[i, k, 1], center[i, k, 2]
            for j in range(n_pts):
                rx, ry, rz = points[i, j, 0] - cx, points[i, j, 1] - cy, points[i, j, 2] - cz
                if is_cyl[i, k]:
                    out[i, j, k] = cylinder_distance(rx, ry, rz, cyl_radius[i, k], half_height[i, k])
                    continue
                best = np.inf
                for b in range(3):
                    if box_used[i, k, b]:
                        d = box_distance(rx - box_offset[i, k, b, 0], ry - box_offset[i, k, b, 1],
                                          rz - box_offset[i, k, b, 2], box_half[i, k, b, 0], box_half[i, k, b, 1],
                                          box_half[i, k, b, 2], box_cos[i, k, 0], box_sin[i, k, 0])
                    else:
                        d = np.inf
                    best = minimum(best, d)
                out[i, j, k] = best
    return out


@njit
def slot_closest(center, cyl_radius, half_height, is_cyl, valid, box_used, box_offset, box_half, box_cos, box_sin):
    """Clearance ``(N, M)`` of each agent (at the origin) to its slots and the closest surface
    points ``(N, M, 3)`` relative to the agent (inf / 0 for invalid slots)."""
    n, m = valid.shape[0], valid.shape[1]
    dist = np.empty((n, m))
    closest = np.zeros((n, m, 3))
    for i in range(n):
        for k in range(m):
            if not valid[i, k]:
                dist[i, k] = np.inf
                continue
            rx, ry, rz = -center[i, k, 0], -center[i, k, 1], -center[i, k, 2]
            if is_cyl[i, k]:
                d, qx, qy, qz = cylinder_closest(rx, ry, rz, cyl_radius[i, k], half_height[i, k])
            else:  # the nearest used box, the first on ties
                d, qx, qy, qz = np.inf, 0.0, 0.0, 0.0
                for b in range(3):
                    ox, oy, oz = box_offset[i, k, b, 0], box_offset[i, k, b, 1], box_offset[i, k, b, 2]
                    db, bx, by, bz = box_closest(rx - ox, ry - oy, rz - oz, box_half[i, k, b, 0],
                                                 box_half[i, k, b, 1], box_half[i, k, b, 2], box_cos[i, k, 0],
                                                 box_sin[i, k, 0])
                    if not box_used[i, k, b]:
                        db = np.inf
                    if b == 0 or db < d:
                        d, qx, qy, qz = db, bx + ox, by + oy, bz + oz
            dist[i, k] = d
            closest[i, k, 0] = qx + center[i, k, 0]
            closest[i, k, 1] = qy + center[i, k, 1]
            closest[i, k, 2] = qz + center[i, k, 2]
    return dist, closest


@njit
def perceive(nb, ob, m, compensate):
    """What :meth:`apf_marl.controllers.perception.Perception.from_batch` computes from the
    neighbour ``(N, K, 8 + m)`` and obstacle ``(N, M, 16)`` views: the neighbours' positions
    (dead-reckoned when ``compensate``), their valid flags, the obstacle slots' valid flags and
    types (the argmax of the one-hot, −1 for an invalid slot)."""
    n, k_slots, m_slots = nb.shape[0], nb.shape[1], ob.shape[1]
    position = np.empty((n, k_slots, 3))
    nb_valid = np.empty((n, k_slots), dtype=np.bool_)
    ob_valid = np.empty((n, m_slots), dtype=np.bool_)
    kind = np.empty((n, m_slots), dtype=np.int64)
    for i in range(n):
        for k in range(k_slots):
            age = nb[i, k, 6 + m]
            for c in range(3):
                position[i, k, c] = nb[i, k, c] + nb[i, k, 3 + c] * age if compensate else nb[i, k, c]
            nb_valid[i, k] = nb[i, k, 7 + m] > 0.5
        for k in range(m_slots):
            ob_valid[i, k] = ob[i, k, 15] > 0.5
            best = 0
            for c in range(3):  # np.argmax: the first maximum, a nan first of all
                v = ob[i, k, c]
                if v != v:
                    best = c
                    break
                if v > ob[i, k, best]:
                    best = c
            kind[i, k] = best if ob_valid[i, k] else -1
    return position, nb_valid, ob_valid, kind
