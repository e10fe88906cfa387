"""A training charge for flying on a collision course with another UAV (a project addition).

The env's own term (``rewards.separation``) charges a step once two UAVs are already closer than
L_safe. Two UAVs that close head on at twice v_max (40 m/s on the swarm fields, 4 m a 0.1 s step)
are inside it two steps after entering a 10 m band, too late to turn. This charge looks ahead
instead: for each pair of flying UAVs it extrapolates both on straight lines at their present
ground velocities and finds the closest point of approach, at

    t* = clip(−(r · v) / |v|², 0, T),   d* = |r + v t*|,

with r and v the other UAV's position and velocity relative to this one and T the horizon (the
closest-point-of-approach test of conflict detection in air traffic control). Each UAV is
charged, per step, ``weight · max(0, 1 − d*/D)`` for the pair with the smallest d*: nothing when
every predicted miss keeps ``distance`` D, the whole weight on a predicted collision course.

Training only, like the geodesic progress: it changes the reward, never the policy's inputs or
any evaluation. It reads the worlds' true positions and velocities (the reward may know what the
policy only hears over the link).
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

__all__ = ["ClosingCharge", "closest_approach"]


def closest_approach(rel: np.ndarray, vel: np.ndarray, horizon: float) -> tuple[np.ndarray, np.ndarray]:
    """The closest point of approach of straight-line motion (module doc): ``rel`` and ``vel``
    ``(..., 3)``, the other body's position and velocity relative to this one; returns t* ``(...)``
    (s, clipped to [0, ``horizon``]) and the offset r + v t* ``(..., 3)`` at that time (its norm is
    the miss distance d*)."""
    speed2 = np.square(vel).sum(axis=-1)
    moving = speed2 > 1e-12
    t = np.where(moving, -(rel * vel).sum(axis=-1) / np.where(moving, speed2, 1.0), 0.0)
    t = np.clip(t, 0.0, horizon)
    return t, rel + vel * t[..., None]


class ClosingCharge:
    """The per-step charge of each UAV for its predicted closest approach to another (module doc).

    ``weight`` ≤ 0 per step; ``horizon`` T (s) > 0; ``distance`` D (m) > 0."""

    def __init__(self, weight: float, horizon: float, distance: float) -> None:
        if not weight <= 0.0:
            raise ValueError(f"closing weight must be ≤ 0 (a charge), got {weight!r}")
        if not horizon > 0.0:
            raise ValueError(f"closing horizon must be > 0 s, got {horizon!r}")
        if not distance > 0.0:
            raise ValueError(f"closing distance must be > 0 m, got {distance!r}")
        self.weight, self.horizon, self.distance = float(weight), float(horizon), float(distance)

    def predicted_miss(self, worlds: Sequence[Any], flying: np.ndarray) -> np.ndarray:
        """``(B, N)``: each UAV's smallest predicted miss distance d* to another flying UAV within
        the horizon (inf for a UAV alone or not flying). ``worlds``: each env's world (``position``
        and ``velocity``, ``(N, 3)``); ``flying`` ``(B, N)``: the UAVs that count."""
        position = np.stack([w.position for w in worlds])  # (B, N, 3)
        velocity = np.stack([w.velocity for w in worlds])
        flying = np.asarray(flying, dtype=bool)
        n = position.shape[1]
        rel = position[:, None, :, :] - position[:, :, None, :]  # [b, i, j]: UAV j seen from UAV i
        vel = velocity[:, None, :, :] - velocity[:, :, None, :]
        _, offset = closest_approach(rel, vel, self.horizon)
        miss = np.sqrt(np.square(offset).sum(axis=-1))
        pair = flying[:, :, None] & flying[:, None, :] & ~np.eye(n, dtype=bool)
        return np.where(pair, miss, np.inf).min(axis=-1, initial=np.inf)

    def __call__(self, worlds: Sequence[Any], flying: np.ndarray) -> np.ndarray:
        """``(B, N)``: the charge of each flying UAV this step (0 for the others)."""
        miss = self.predicted_miss(worlds, flying)
        return self.weight * np.clip(1.0 - miss / self.distance, 0.0, 1.0)
