"""The surfaces around a UAV as a learned policy can read them: range rays and closest points.

The env's obstacle slots carry each sensed obstacle's full geometry (type, centre, size, yaw,
thickness), which a scripted controller turns into distances exactly
(:class:`~apf_marl.controllers.perception.SlotGeometry`). A small MLP has to learn that
geometry from the raw numbers, and for a U-shape — 400–800 m wide, its centre far from the wall
the UAV is about to meet — it mostly does not (``baselines/rl``: the policies trained on the raw
slots end most failed missions in an obstacle). This module hands the policy two things the
geometry implies, both in the UAV's heading frame:

* **range rays**: the free distance along a fixed fan of directions, by sphere tracing
  (J. C. Hart, "Sphere tracing", The Visual Computer 12, 1996) on the signed distance of the
  sensed slots together with the field's bounds (floor, ceiling, walls: leaving the field ends a
  mission as a collision does), divided by the ray length;
* **closest points**: for every obstacle slot the vector to its nearest surface point, divided by
  the sensing range ρ0 (the direction an APF's repulsion uses; 0 for an empty slot).

Hand-written because no library we depend on traces signed distances of these primitives; it
reuses the controllers' exact slot distances, so the rays and the APFs see the same surfaces.
"""

from __future__ import annotations

import numpy as np

from apf_marl import _jit
from apf_marl.controllers.perception import SlotGeometry
from apf_marl.environment.observation import ObservationLayout, decode
from apf_marl.training.compiled_rays import RayQuery, trace_rays
from apf_marl.training.frames import to_heading_frame_3d

__all__ = ["RAY_DIRECTIONS", "RAY_LENGTH", "SurfaceView", "bounds_clearance"]

RAY_LENGTH = 200.0
"""Length of every ray, m: 10 s of flight at 20 m/s, half the seed-000 sensing range."""

_YAWS_DEG = (-90.0, -67.5, -45.0, -30.0, -15.0, 0.0, 15.0, 30.0, 45.0, 67.5, 90.0)
_PITCHED_DEG = ((0.0, 25.0), (0.0, -25.0))  # (yaw, pitch): ahead and up, ahead and down


def _directions() -> np.ndarray:
    angles = [(y, 0.0) for y in _YAWS_DEG] + list(_PITCHED_DEG)
    out = []
    for yaw, pitch in angles:
        a, b = np.radians(yaw), np.radians(pitch)
        out.append((np.cos(b) * np.cos(a), np.cos(b) * np.sin(a), np.sin(b)))
    return np.array(out)


RAY_DIRECTIONS = _directions()
"""``(13, 3)`` unit rays in the heading frame (x forward, y left, z up): eleven level ones from
90° right to 90° left, one 25° up and one 25° down, straight ahead."""

_ITERATIONS = 24
_HIT = 1.0  # a ray ends within this distance of a surface, m
_MIN_STEP = 2.0  # m: grazing rays advance at least this far an iteration


def bounds_clearance(points: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Distance from absolute points ``(..., 3)`` to the nearest face of the field ``[low, high]``
    (walls, floor, ceiling; negative outside)."""
    return np.minimum(points - low, high - points).min(axis=-1)


class SurfaceView:
    """``(N, raw)`` observations → ``(N, n_rays + 3·M)`` ray ranges and closest-point vectors.

    ``low``/``high``: the field's bounds, which the rays see as walls; ``reach``: ρ0, the scale of
    the closest-point vectors.
    """

    def __init__(self, layout: ObservationLayout, low: np.ndarray, high: np.ndarray, reach: float) -> None:
        self.layout = layout
        self.low = np.asarray(low, dtype=float)
        self.high = np.asarray(high, dtype=float)
        self.reach = float(reach)
        self.n_rays = len(RAY_DIRECTIONS)
        self.size = self.n_rays + 3 * layout.n_obstacles

    def rays(self, slots: SlotGeometry, position: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
        """Free length of each ray over :data:`RAY_LENGTH`, ``(N, n_rays)`` in [0, 1]."""
        d = RAY_DIRECTIONS
        world = np.stack([cos[:, None] * d[None, :, 0] - sin[:, None] * d[None, :, 1],
                          sin[:, None] * d[None, :, 0] + cos[:, None] * d[None, :, 1],
                          np.broadcast_to(d[None, :, 2], (len(cos), len(d)))], axis=-1)  # (N, R, 3)
        if _jit.ENABLED:
            query = RayQuery(world, np.ascontiguousarray(position, dtype=np.float64), self.low, self.high, RAY_LENGTH,
                             _ITERATIONS, _HIT, _MIN_STEP)
            return trace_rays(tuple(query), tuple(slots.kernel_tables()))
        t = np.zeros(world.shape[:2])
        done = np.zeros(t.shape, dtype=bool)
        for _ in range(_ITERATIONS):
            points = t[..., None] * world
            clearance = bounds_clearance(points + position[:, None, :], self.low, self.high)
            if slots.any:
                clearance = np.minimum(clearance, slots.distance(points).min(axis=-1))
            done |= clearance < _HIT
            t = np.where(done, t, np.minimum(t + np.maximum(clearance, _MIN_STEP), RAY_LENGTH))
            done |= t >= RAY_LENGTH
            if done.all():
                break
        return t / RAY_LENGTH

    def closest_points(self, slots: SlotGeometry, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
        """Each slot's nearest surface point, heading frame, over ρ0: ``(N, 3·M)`` (0 if empty)."""
        _, q = slots.closest()
        return to_heading_frame_3d(q, cos[:, None], sin[:, None], self.reach).reshape(len(cos), -1)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)[:, :self.layout.size]
        f = decode(obs, self.layout)
        slots = SlotGeometry(f["obstacles"])
        heading = f["heading"]
        cos, sin = np.cos(heading), np.sin(heading)
        return np.concatenate([self.rays(slots, f["position"], cos, sin),
                               self.closest_points(slots, cos, sin)], axis=1)
