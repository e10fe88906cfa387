"""Vectorised signed distances and closest surface points for the obstacle primitives.

Every function evaluates all query points against all primitives at once and returns arrays of
shape ``(N, P)`` (distances) and ``(N, P, 3)`` (closest points).  Distances are *signed*:
positive outside the solid, negative inside, zero on the surface.  World frame: x east, y north,
z up, metres; yaw is measured from +x counter-clockwise, radians.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "box_distance_rel",
    "box_signed_distance",
    "cylinder_distance_rel",
    "cylinder_signed_distance",
    "rotate_z",
    "segment_point_distance",
    "segment_segment_min_distance",
]


def rotate_z(vectors: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 3)`` vectors about +z by ``yaw`` (broadcast against the leading axes)."""
    c, s = np.cos(yaw), np.sin(yaw)
    x, y = vectors[..., 0], vectors[..., 1]
    return np.stack([c * x - s * y, s * x + c * y, vectors[..., 2]], axis=-1)


def cylinder_signed_distance(
    points: np.ndarray,
    centers_xy: np.ndarray,
    radii: np.ndarray,
    z_low: np.ndarray,
    z_high: np.ndarray,
    with_closest: bool = False,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Exact signed distance from ``points (N, 3)`` to capped vertical cylinders ``(P,)``.

    The solid is ``{‖xy − c‖ ≤ r, z_low ≤ z ≤ z_high}``.  The closest point returned lies on the
    cylinder's surface (side wall, top or bottom disc).
    """
    d_xy = points[:, None, :2] - centers_xy[None, :, :]  # (N, P, 2)
    rho = np.sqrt(np.einsum("npk,npk->np", d_xy, d_xy))
    radial = rho - radii[None, :]
    z = points[:, None, 2]
    vertical = np.maximum(z_low[None, :] - z, z - z_high[None, :])
    outside = np.hypot(np.maximum(radial, 0.0), np.maximum(vertical, 0.0))
    inside = np.minimum(np.maximum(radial, vertical), 0.0)
    dist = outside + inside
    if not with_closest:
        return dist, None

    safe_rho = np.where(rho > 0.0, rho, 1.0)
    unit = np.where((rho > 0.0)[..., None], d_xy / safe_rho[..., None], np.array([1.0, 0.0]))
    r = radii[None, :]
    is_inside = (radial < 0.0) & (vertical < 0.0)
    # Outside: clamp radially and vertically.  Inside: project to the nearest face.
    rho_q = np.where(is_inside & (radial >= vertical), r, np.minimum(rho, r))
    zq = np.clip(np.broadcast_to(z, dist.shape), z_low[None, :], z_high[None, :])
    to_cap = is_inside & (vertical > radial)
    nearer_top = (z_high[None, :] - z) < (z - z_low[None, :])
    cap_z = np.where(nearer_top, z_high[None, :], z_low[None, :])
    zq = np.where(to_cap, cap_z, zq)
    rho_q = np.where(to_cap, rho, rho_q)
    closest = np.empty(dist.shape + (3,))
    closest[..., :2] = centers_xy[None, :, :] + unit * rho_q[..., None]
    closest[..., 2] = zq
    return dist, closest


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


def box_signed_distance(
    points: np.ndarray,
    centers: np.ndarray,
    half_sizes: np.ndarray,
    yaw: np.ndarray,
    with_closest: bool = False,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Exact signed distance from ``points (N, 3)`` to boxes yawed about +z ``(P,)``."""
    rel = points[:, None, :] - centers[None, :, :]  # (N, P, 3)
    local = rotate_z(rel, -yaw[None, :])
    q = np.abs(local) - half_sizes[None, :, :]
    outside = np.sqrt(np.einsum("npk,npk->np", np.maximum(q, 0.0), np.maximum(q, 0.0)))
    q_max = q.max(axis=-1)
    dist = outside + np.minimum(q_max, 0.0)
    if not with_closest:
        return dist, None

    h = np.broadcast_to(half_sizes[None, :, :], local.shape)
    local_q = np.clip(local, -h, h)
    is_inside = q_max < 0.0
    if np.any(is_inside):
        axis = q.argmax(axis=-1)
        face = np.take_along_axis(np.where(local >= 0.0, h, -h), axis[..., None], axis=-1)
        pushed = local.copy()
        np.put_along_axis(pushed, axis[..., None], face, axis=-1)
        local_q = np.where(is_inside[..., None], pushed, local_q)
    closest = rotate_z(local_q, yaw[None, :]) + centers[None, :, :]
    return dist, closest


def segment_point_distance(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Distance from points ``p`` to the segments ``a → b`` (all ``(N, 3)``)."""
    ab = b - a
    denom = np.einsum("nk,nk->n", ab, ab)
    t = np.einsum("nk,nk->n", p - a, ab) / np.where(denom > 0.0, denom, 1.0)
    t = np.clip(np.where(denom > 0.0, t, 0.0), 0.0, 1.0)
    closest = a + ab * t[:, None]
    return np.linalg.norm(p - closest, axis=1)


def segment_segment_min_distance(
    a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Minimum distance between every pair of points moving linearly over one step.

    Point i moves ``a0[i] → a1[i]`` while point j moves ``b0[j] → b1[j]`` over the same interval
    (both parametrised by s ∈ [0, 1]).  Returns ``(d_min (N, M), s_min (N, M))``: the closest
    point of approach of the relative motion, clipped to the step.
    """
    r0 = b0[None, :, :] - a0[:, None, :]
    w = (b1 - b0)[None, :, :] - (a1 - a0)[:, None, :]
    ww = np.einsum("nmk,nmk->nm", w, w)
    s = -np.einsum("nmk,nmk->nm", r0, w) / np.where(ww > 0.0, ww, 1.0)
    s = np.clip(np.where(ww > 0.0, s, 0.0), 0.0, 1.0)
    rel = r0 + w * s[..., None]
    return np.sqrt(np.einsum("nmk,nmk->nm", rel, rel)), s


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
    z_q = np.clip(rel[..., 2], -half_heights, half_heights)
    z_q = np.where(to_cap, np.where(rel[..., 2] >= 0.0, half_heights, -half_heights), z_q)
    closest = np.stack([ux * rho_q, uy * rho_q, z_q], axis=-1)
    return dist, closest


def box_closest_rel(
    rel: np.ndarray, half_sizes: np.ndarray, cos_yaw: np.ndarray, sin_yaw: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance and closest surface point of yawed boxes, as offsets from the centre."""
    lx = cos_yaw * rel[..., 0] + sin_yaw * rel[..., 1]
    ly = cos_yaw * rel[..., 1] - sin_yaw * rel[..., 0]
    local = np.stack([lx, ly, rel[..., 2]], axis=-1)
    h = np.broadcast_to(half_sizes, local.shape)
    q = np.abs(local) - h
    outside = np.sqrt((np.maximum(q, 0.0) ** 2).sum(axis=-1))
    q_max = q.max(axis=-1)
    dist = outside + np.minimum(q_max, 0.0)
    local_q = np.clip(local, -h, h)
    inside = q_max < 0.0
    if np.any(inside):
        axis = q.argmax(axis=-1)[..., None]
        face = np.take_along_axis(np.where(local >= 0.0, h, -h), axis, axis=-1)
        pushed = local.copy()
        np.put_along_axis(pushed, axis, face, axis=-1)
        local_q = np.where(inside[..., None], pushed, local_q)
    cx = cos_yaw * local_q[..., 0] - sin_yaw * local_q[..., 1]
    cy = sin_yaw * local_q[..., 0] + cos_yaw * local_q[..., 1]
    return dist, np.stack([cx, cy, local_q[..., 2]], axis=-1)
