"""Compiled sphere tracing of :class:`~apf_marl.training.surface.SurfaceView`'s range rays.

It mirrors :meth:`SurfaceView.rays` operation for operation, one ray at a time where the
reference advances every ray of the batch together; a ray's steps are the same either way, so
the ranges are bit-identical (``tests/test_surface_features.py`` checks them).  A flown policy
traces 13 rays a step for one UAV, where numpy's per-call overhead, not the arithmetic, set the
cost (``benchmarks/surface_rays.py``).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from apf_marl._jit import njit
from apf_marl.controllers.compiled import SlotTables, _slot_distance_at
from apf_marl.world.compiled import minimum

__all__ = ["RayQuery", "trace_rays"]


class RayQuery(NamedTuple):
    """The rays to trace: ``(N, R, 3)`` unit directions in the world frame from each UAV's
    ``(N, 3)`` position, the field's bounds and the tracer's constants (surface.py)."""

    directions: np.ndarray
    position: np.ndarray
    low: np.ndarray  # (3,)
    high: np.ndarray  # (3,)
    length: float
    iterations: int
    hit: float
    min_step: float


@njit
def trace_rays(q, t):
    """Free length of each ray of ``q`` (:class:`RayQuery`) among the slots ``t``
    (:class:`~apf_marl.controllers.compiled.SlotTables`), both passed as plain tuples, over the
    ray length: ``(N, R)`` in [0, 1]."""
    q = RayQuery(*q)
    t = SlotTables(*t)
    n, rays = q.directions.shape[0], q.directions.shape[1]
    out = np.empty((n, rays))
    for i in range(n):
        for r in range(rays):
            dx, dy, dz = q.directions[i, r, 0], q.directions[i, r, 1], q.directions[i, r, 2]
            s = 0.0
            for _ in range(q.iterations):
                px, py, pz = s * dx, s * dy, s * dz
                ax, ay, az = px + q.position[i, 0], py + q.position[i, 1], pz + q.position[i, 2]
                near = minimum(minimum(minimum(ax - q.low[0], q.high[0] - ax), minimum(ay - q.low[1], q.high[1] - ay)),
                               minimum(az - q.low[2], q.high[2] - az))
                for k in range(t.valid.shape[1]):  # nothing sensed: every slot invalid
                    if t.valid[i, k]:
                        d = _slot_distance_at(px - t.center[i, k, 0], py - t.center[i, k, 1],
                                              pz - t.center[i, k, 2], i, k, t)
                        near = minimum(near, d)
                if near < q.hit:
                    break
                s = min(s + max(near, q.min_step), q.length)
                if s >= q.length:
                    break
            out[i, r] = s / q.length
    return out
