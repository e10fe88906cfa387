"""Vectorised signed distances and closest surface points for the obstacle primitives.

Every function evaluates all query points against all primitives at once and returns arrays of
shape ``(N, P)`` (distances) and ``(N, P, 3)`` (closest points).  Distances are *signed*:
positive outside the solid, negative inside, zero on the surface.  World frame: x east, y north,
z up, metres; yaw is measured from +x counter-clockwise, radians.
"""

from __future__ import annotations

import numpy as np

from apf_marl._fast import clip, stack_last

__all__ = [
    "box_closest_rel",
    "box_distance_rel",
    "cylinder_closest_rel",
    "cylinder_distance_rel",
    "rotate_z",
]


def rotate_z(vectors: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 3)`` vectors about +z by ``yaw`` (broadcast against the leading axes)."""
    c, s = np.cos(yaw), np.sin(yaw)
    x, y = vectors[..., 0], vectors[..., 1]
    return np.stack([c * x - s * y, s * x + c * y, vectors[..., 2]], axis=-1)


def cylinder_distance_rel(rel: np.ndarray, radii: np.ndarray, half_heights: np.ndarray) -> np.ndarray:
    """Signed distance only, from offsets ``rel (..., 3)`` to the cylinders' centres.

    Parameters broadcast against ``rel[..., 0]``: all points × all cylinders or point–cylinder pairs.
    """
    radial = np.sqrt(rel[..., 0] ** 2 + rel[..., 1] ** 2) - radii
    vertical = np.abs(rel[..., 2]) - half_heights
    outside = np.sqrt(np.maximum(radial, 0.0) ** 2 + np.maximum(vertical, 0.0) ** 2)
    return outside + np.minimum(np.maximum(radial, vertical), 0.0)


def box_distance_rel(
    rel: np.ndarray, half_sizes: np.ndarray, cos_yaw: np.ndarray, sin_yaw: np.ndarray
) -> np.ndarray:
    """Signed distance only, from offsets ``rel (..., 3)`` to the boxes' centres.

    ``half_sizes (..., 3)`` and the yaw's cos / sin broadcast against ``rel``.
    """
    q = np.empty_like(rel)
    q[..., 0] = np.abs(cos_yaw * rel[..., 0] + sin_yaw * rel[..., 1])
    q[..., 1] = np.abs(cos_yaw * rel[..., 1] - sin_yaw * rel[..., 0])
    q[..., 2] = np.abs(rel[..., 2])
    q -= half_sizes
    outside = np.sqrt((np.maximum(q, 0.0) ** 2).sum(axis=-1))
    return outside + np.minimum(q.max(axis=-1), 0.0)


def cylinder_closest_rel(
    rel: np.ndarray, radii: np.ndarray, half_heights: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance and closest surface point, as offsets ``rel (..., 3)`` from the centre.

    Returns ``(dist (...), closest (..., 3))`` with the closest point relative to the centre.
    """
    rho = np.sqrt(rel[..., 0] ** 2 + rel[..., 1] ** 2)
    radial = rho - radii
    vertical = np.abs(rel[..., 2]) - half_heights
    outside = np.sqrt(np.maximum(radial, 0.0) ** 2 + np.maximum(vertical, 0.0) ** 2)
    dist = outside + np.minimum(np.maximum(radial, vertical), 0.0)
    safe = np.where(rho > 0.0, rho, 1.0)
    ux = np.where(rho > 0.0, rel[..., 0] / safe, 1.0)
    uy = np.where(rho > 0.0, rel[..., 1] / safe, 0.0)
    inside = dist < 0.0
    to_side = inside & (radial >= vertical)
    to_cap = inside & ~to_side
    rho_q = np.where(to_side, radii, np.minimum(rho, radii))
    z_q = clip(rel[..., 2], -half_heights, half_heights)
    z_q = np.where(to_cap, np.where(rel[..., 2] >= 0.0, half_heights, -half_heights), z_q)
    closest = stack_last(ux * rho_q, uy * rho_q, z_q)
    return dist, closest


def box_closest_rel(
    rel: np.ndarray, half_sizes: np.ndarray, cos_yaw: np.ndarray, sin_yaw: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance and closest surface point of yawed boxes, as offsets from the centre."""
    lx = cos_yaw * rel[..., 0] + sin_yaw * rel[..., 1]
    ly = cos_yaw * rel[..., 1] - sin_yaw * rel[..., 0]
    local = stack_last(lx, ly, rel[..., 2])
    h = half_sizes
    q = np.abs(local) - h
    outside = np.sqrt((np.maximum(q, 0.0) ** 2).sum(axis=-1))
    q_max = q.max(axis=-1)
    dist = outside + np.minimum(q_max, 0.0)
    local_q = clip(local, -h, h)
    inside = q_max < 0.0
    if np.any(inside):
        axis = q.argmax(axis=-1)[..., None]
        face = np.take_along_axis(np.where(local >= 0.0, h, -h), axis, axis=-1)
        pushed = local.copy()
        np.put_along_axis(pushed, axis, face, axis=-1)
        local_q = np.where(inside[..., None], pushed, local_q)
    cx = cos_yaw * local_q[..., 0] - sin_yaw * local_q[..., 1]
    cy = sin_yaw * local_q[..., 0] + cos_yaw * local_q[..., 1]
    return dist, stack_last(cx, cy, local_q[..., 2])
