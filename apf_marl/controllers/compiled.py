"""Compiled kernels of the controllers' obstacle queries (used when :data:`apf_marl._jit.ENABLED`).

They mirror :meth:`apf_marl.controllers.perception.SlotGeometry.distance` and ``closest``
operation for operation (see :mod:`apf_marl.world.compiled`); ``tests/test_compiled.py`` checks
that the results are bit-identical.  Offsets are formed as in the reference: a box is queried at
``(p − slot centre) − box offset``.
"""

from __future__ import annotations

import math

import numpy as np

from apf_marl._jit import njit
from apf_marl.world.compiled import box_closest, box_distance, cylinder_closest, cylinder_distance, minimum
from apf_marl.world.obstacles import BOX, CYLINDER, U_SHAPE

__all__ = ["perceive", "perception", "slot_closest", "slot_distance", "slot_tables"]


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


@njit
def slot_tables(ob, valid, kind):
    """:class:`apf_marl.controllers.perception.SlotGeometry`'s tables (``kernel_tables``' order)
    from the obstacle block ``(N, M, 16)``, its valid flags and types; formed for every slot,
    which changes no answer (the queries skip invalid slots and box tables of cylinders)."""
    n, m = valid.shape
    center = np.empty((n, m, 3))
    cyl_radius, half_height = np.empty((n, m)), np.empty((n, m))
    is_cyl = np.empty((n, m), dtype=np.bool_)
    box_used = np.zeros((n, m, 3), dtype=np.bool_)
    box_offset, box_half = np.empty((n, m, 3, 3)), np.empty((n, m, 3, 3))
    box_cos, box_sin = np.empty((n, m, 1)), np.empty((n, m, 1))
    local = np.empty((3, 3))
    for i in range(n):
        for k in range(m):
            for c in range(3):
                center[i, k, c] = ob[i, k, 3 + c]
            depth, width, height, thickness = ob[i, k, 6], ob[i, k, 7], ob[i, k, 8], ob[i, k, 9]
            cyl_radius[i, k], half_height[i, k] = depth / 2, height / 2
            is_cyl[i, k] = valid[i, k] and kind[i, k] == CYLINDER
            shaped = valid[i, k] and (kind[i, k] == BOX or kind[i, k] == U_SHAPE)
            h = box_half[i, k]
            if kind[i, k] == BOX:  # one box, centred
                local[:, :] = 0.0
                h[0, 0], h[0, 1], h[0, 2] = depth / 2, width / 2, height / 2
                box_used[i, k, 0] = shaped
            else:  # obstacles.u_shape_boxes: base, +y arm, −y arm
                half_t, half_w = thickness / 2, width / 2
                local[:, :] = 0.0
                local[0, 0] = -depth / 2 + half_t
                local[1, 0], local[1, 1] = half_t, half_w - half_t
                local[2, 0], local[2, 1] = half_t, -width / 2 + half_t
                h[0, 0], h[0, 1] = half_t, half_w
                for b in range(1, 3):
                    h[b, 0], h[b, 1] = (depth - thickness) / 2, half_t
                box_used[i, k, :] = shaped
            if kind[i, k] == BOX:  # the arms' rows of a box keep u_shape_boxes' values (unused)
                half_t = thickness / 2
                for b in range(1, 3):
                    h[b, 0], h[b, 1] = (depth - thickness) / 2, half_t
            for b in range(3):
                h[b, 2] = height / 2
            cs, sn = math.cos(ob[i, k, 10]), math.sin(ob[i, k, 10])
            box_cos[i, k, 0], box_sin[i, k, 0] = cs, sn
            for b in range(3):
                box_offset[i, k, b, 0] = cs * local[b, 0] - sn * local[b, 1]
                box_offset[i, k, b, 1] = sn * local[b, 0] + cs * local[b, 1]
                box_offset[i, k, b, 2] = local[b, 2]
    return center, cyl_radius, half_height, is_cyl, valid, box_used, box_offset, box_half, box_cos, box_sin


@njit
def perception(obs, nb_start, n_neighbors, ob_start, n_obstacles, m, compensate):
    """What the negotiated APF's kernel reads of :class:`Perception` for a batch of observations
    ``(N, size)`` (``Perception.from_batch`` and ``SlotGeometry``): ``(heading, gamma, velocity,
    speed, position, goal, goal_distance, nb_position, nb_velocity, nb_valid, nb_message, nb_age,
    tables, kind, has_box)``."""
    n = obs.shape[0]
    nb_size = 8 + m
    nb = np.empty((n, n_neighbors, nb_size))
    ob = np.empty((n, n_obstacles, 16))
    position, velocity, goal = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    speed, heading, gamma, goal_distance = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        for c in range(3):
            position[i, c], velocity[i, c], goal[i, c] = obs[i, c], obs[i, 3 + c], obs[i, 9 + c]
        speed[i], heading[i], gamma[i], goal_distance[i] = obs[i, 6], obs[i, 7], obs[i, 8], obs[i, 12]
        for k in range(n_neighbors):
            for c in range(nb_size):
                nb[i, k, c] = obs[i, nb_start + k * nb_size + c]
        for k in range(n_obstacles):
            for c in range(16):
                ob[i, k, c] = obs[i, ob_start + k * 16 + c]
    nb_position, nb_valid, ob_valid, kind = perceive(nb, ob, m, compensate)
    has_box = False
    for i in range(n):
        for k in range(n_obstacles):
            has_box = has_box or (ob_valid[i, k] and (kind[i, k] == BOX or kind[i, k] == U_SHAPE))
    return (heading, gamma, velocity, speed, position, goal, goal_distance, nb_position, nb[:, :, 3:6], nb_valid,
            nb[:, :, 6:6 + m], nb[:, :, 6 + m], slot_tables(ob, ob_valid, kind), kind, has_box)
