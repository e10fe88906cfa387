"""Compiled kernels of the controllers' obstacle queries (used when :data:`apf_marl._jit.ENABLED`).

They mirror :meth:`apf_marl.controllers.perception.SlotGeometry.distance` and ``closest``
operation for operation (see :mod:`apf_marl.world.compiled`); ``tests/test_compiled.py`` checks
that the results are bit-identical.  Offsets are formed as in the reference: a box is queried at
``(p − slot centre) − box offset``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from apf_marl._jit import njit, prange
from apf_marl.slots import (
    GAMMA, GOAL_DISTANCE, GOAL_VECTOR, HEADING, NB_FIXED_SIZE, NB_MESSAGE, NB_POSITION, NB_VELOCITY, OB_CENTER,
    OB_DIMENSIONS, OB_THICKNESS, OB_TYPE, OB_VALID, OB_VELOCITY, OBSTACLE_SLOT_SIZE, POSITION, SPEED, VELOCITY,
)
from apf_marl.world.compiled import box_closest, box_distance, cylinder_closest, cylinder_distance, minimum
from apf_marl.world.obstacles import BOX, CYLINDER, U_SHAPE

__all__ = ["THREADS_MIN_AGENTS", "Sensed", "SlotTables", "perceive", "perception", "slot_closest", "slot_distance",
           "slot_distance_moving", "slot_distance_moving_threads", "slot_tables"]


class SlotTables(NamedTuple):
    """Each agent's sensed obstacle slots as the distance kernels read them
    (:meth:`apf_marl.controllers.perception.SlotGeometry.kernel_tables`): ``(N, M, ...)``."""

    center: np.ndarray  # (N, M, 3) slot centre relative to the agent
    cyl_radius: np.ndarray  # (N, M)
    half_height: np.ndarray  # (N, M)
    is_cyl: np.ndarray  # (N, M) bool: a valid cylinder slot
    valid: np.ndarray  # (N, M) bool
    box_used: np.ndarray  # (N, M, 3) bool: which of the slot's three box primitives exist
    box_offset: np.ndarray  # (N, M, 3, 3) primitive centre relative to the slot centre
    box_half: np.ndarray  # (N, M, 3, 3) half extents
    box_cos: np.ndarray  # (N, M, 1) cos of the slot's yaw
    box_sin: np.ndarray  # (N, M, 1)
    velocity: np.ndarray  # (N, M, 3) the obstacle's velocity (moving obstacles)


class Sensed(NamedTuple):
    """What :func:`perception` reads of a batch of observations (``Perception`` and its
    ``SlotGeometry``, for the negotiated APF's kernel)."""

    heading: np.ndarray
    gamma: np.ndarray
    velocity: np.ndarray  # (N, 3)
    speed: np.ndarray
    position: np.ndarray  # (N, 3)
    goal: np.ndarray  # (N, 3) goal − position
    goal_distance: np.ndarray
    nb_position: np.ndarray  # (N, K, 3) relative, dead-reckoned
    nb_velocity: np.ndarray  # (N, K, 3)
    nb_valid: np.ndarray  # (N, K) bool
    nb_message: np.ndarray  # (N, K, m)
    nb_age: np.ndarray  # (N, K)
    tables: SlotTables
    kind: np.ndarray  # (N, M) obstacle kind, −1: invalid slot
    has_box: bool  # any valid box or U-shape slot


@njit(inline=True)
def _slot_distance_at(rx, ry, rz, i, k, t):
    """Signed distance from a point at (rx, ry, rz) from slot (i, k)'s centre to that slot."""
    if t.is_cyl[i, k]:
        return cylinder_distance(rx, ry, rz, t.cyl_radius[i, k], t.half_height[i, k])
    best = np.inf
    for b in range(3):
        if t.box_used[i, k, b]:
            d = box_distance(rx - t.box_offset[i, k, b, 0], ry - t.box_offset[i, k, b, 1],
                             rz - t.box_offset[i, k, b, 2], t.box_half[i, k, b, 0], t.box_half[i, k, b, 1],
                             t.box_half[i, k, b, 2], t.box_cos[i, k, 0], t.box_sin[i, k, 0])
        else:
            d = np.inf
        best = minimum(best, d)
    return best


@njit
def slot_distance(points, t):
    """Signed distance from ``points (N, S, 3)`` (agent-relative) to each agent's slots ``t``
    (:class:`SlotTables`, passed by Python as a plain tuple): ``(N, S, M)`` — the slots where
    they stand (:func:`slot_distance_moving` at time 0: centre + velocity · 0 is the centre)."""
    return slot_distance_moving(points, np.zeros(points.shape[1]), t)


@njit
def slot_distance_moving(points, times, t):
    """:func:`slot_distance` of the points of a predicted path, sample j at ``times[j]``, against
    each slot moved on by its velocity to that time, centre + velocity · times[j] (the negotiated
    APF's ``predict_obstacle_motion``): ``(N, S, M)``."""
    t = SlotTables(*t)
    out = np.empty((points.shape[0], points.shape[1], t.valid.shape[1]))
    for i in range(points.shape[0]):
        _slot_distance_row(points, times, t, out, i)
    return out


THREADS_MIN_AGENTS = 256
"""From this many agents on, :func:`slot_distance_moving_threads` spreads the agents over numba's
threads (each agent's row is computed alone, so the result is the same bits)."""


@njit(parallel=True)
def slot_distance_moving_threads(points, times, t):
    """:func:`slot_distance_moving` with the agents spread over numba's threads."""
    t = SlotTables(*t)
    out = np.empty((points.shape[0], points.shape[1], t.valid.shape[1]))
    for i in prange(points.shape[0]):
        _slot_distance_row(points, times, t, out, i)
    return out


@njit(inline=True)
def _slot_distance_row(points, times, t, out, i):
    """Row ``i`` of :func:`slot_distance_moving`."""
    center, valid, velocity = t.center, t.valid, t.velocity
    for k in range(valid.shape[1]):
        if not valid[i, k]:
            out[i, :, k] = np.inf
            continue
        for j in range(points.shape[1]):
            cx = center[i, k, 0] + velocity[i, k, 0] * times[j]
            cy = center[i, k, 1] + velocity[i, k, 1] * times[j]
            cz = center[i, k, 2] + velocity[i, k, 2] * times[j]
            out[i, j, k] = _slot_distance_at(points[i, j, 0] - cx, points[i, j, 1] - cy, points[i, j, 2] - cz,
                                             i, k, t)


@njit
def slot_closest(t):
    """Clearance ``(N, M)`` of each agent (at the origin) to its slots ``t`` (:class:`SlotTables`)
    and the closest surface points ``(N, M, 3)`` relative to the agent (inf / 0 for invalid slots)."""
    t = SlotTables(*t)  # Python passes a plain tuple (world/compiled.py's module doc says why)
    center, cyl_radius, half_height, is_cyl, valid = t.center, t.cyl_radius, t.half_height, t.is_cyl, t.valid
    box_used, box_offset, box_half, box_cos, box_sin = t.box_used, t.box_offset, t.box_half, t.box_cos, t.box_sin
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
    neighbor ``(N, K, 8 + m)`` and obstacle ``(N, M, 16)`` views: the neighbors' positions
    (dead-reckoned when ``compensate``), their valid flags, the obstacle slots' valid flags and
    types (the argmax of the one-hot, −1 for an invalid slot)."""
    n, k_slots, m_slots = nb.shape[0], nb.shape[1], ob.shape[1]
    position = np.empty((n, k_slots, 3))
    nb_valid = np.empty((n, k_slots), dtype=np.bool_)
    ob_valid = np.empty((n, m_slots), dtype=np.bool_)
    kind = np.empty((n, m_slots), dtype=np.int64)
    for i in range(n):
        for k in range(k_slots):
            age = nb[i, k, NB_MESSAGE + m]  # the slot's tail: age, valid
            for c in range(3):
                rel = nb[i, k, NB_POSITION + c]
                position[i, k, c] = rel + nb[i, k, NB_VELOCITY + c] * age if compensate else rel
            nb_valid[i, k] = nb[i, k, NB_MESSAGE + m + 1] > 0.5
        for k in range(m_slots):
            ob_valid[i, k] = ob[i, k, OB_VALID] > 0.5
            best = 0
            for c in range(3):  # np.argmax: the first maximum, a nan first of all
                v = ob[i, k, OB_TYPE + c]
                if v != v:
                    best = c
                    break
                if v > ob[i, k, OB_TYPE + best]:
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
                center[i, k, c] = ob[i, k, OB_CENTER + c]
            depth, width, height = ob[i, k, OB_DIMENSIONS], ob[i, k, OB_DIMENSIONS + 1], ob[i, k, OB_DIMENSIONS + 2]
            thickness = ob[i, k, OB_THICKNESS]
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
    velocity = np.empty((n, m, 3))
    for i in range(n):
        for k in range(m):
            for c in range(3):
                velocity[i, k, c] = ob[i, k, OB_VELOCITY + c]
    return SlotTables(center, cyl_radius, half_height, is_cyl, valid, box_used, box_offset, box_half, box_cos, box_sin,
                      velocity)


@njit
def perception(obs, nb_start, n_neighbors, ob_start, n_obstacles, m, compensate):
    """What the negotiated APF's kernel reads of :class:`Perception` for a batch of observations
    ``(N, size)`` (``Perception.from_batch`` and ``SlotGeometry``): a :class:`Sensed`."""
    n = obs.shape[0]
    nb_size = NB_FIXED_SIZE + m
    nb = np.empty((n, n_neighbors, nb_size))
    ob = np.empty((n, n_obstacles, OBSTACLE_SLOT_SIZE))
    position, velocity, goal = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    speed, heading, gamma, goal_distance = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        for c in range(3):
            position[i, c], velocity[i, c] = obs[i, POSITION + c], obs[i, VELOCITY + c]
            goal[i, c] = obs[i, GOAL_VECTOR + c]
        speed[i], heading[i], gamma[i] = obs[i, SPEED], obs[i, HEADING], obs[i, GAMMA]
        goal_distance[i] = obs[i, GOAL_DISTANCE]
        for k in range(n_neighbors):
            for c in range(nb_size):
                nb[i, k, c] = obs[i, nb_start + k * nb_size + c]
        for k in range(n_obstacles):
            for c in range(OBSTACLE_SLOT_SIZE):
                ob[i, k, c] = obs[i, ob_start + k * OBSTACLE_SLOT_SIZE + c]
    nb_position, nb_valid, ob_valid, kind = perceive(nb, ob, m, compensate)
    has_box = False
    for i in range(n):
        for k in range(n_obstacles):
            has_box = has_box or (ob_valid[i, k] and (kind[i, k] == BOX or kind[i, k] == U_SHAPE))
    nb_velocity = nb[:, :, NB_VELOCITY:NB_VELOCITY + 3]
    nb_message, nb_age = nb[:, :, NB_MESSAGE:NB_MESSAGE + m], nb[:, :, NB_MESSAGE + m]
    return Sensed(heading, gamma, velocity, speed, position, goal, goal_distance, nb_position, nb_velocity, nb_valid,
                  nb_message, nb_age, slot_tables(ob, ob_valid, kind), kind, has_box)
