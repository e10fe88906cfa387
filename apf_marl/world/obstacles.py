"""Obstacle field: cylinders, yawed boxes and U-shapes as one struct-of-arrays.

Each obstacle has one id and is made of primitives: a cylinder is one cylinder primitive, a box
one box primitive, a U-shape three box primitives (base and two arms) that move together.
Queries return per-*obstacle* values (the minimum over its primitives), for all query points at
once.
"""

from __future__ import annotations

import copy

from dataclasses import dataclass

import numpy as np

from apf_marl import _jit
from apf_marl import slots as S
from apf_marl.world import compiled
from apf_marl.world.angles import wrap_angle
from apf_marl.world.motion import reflect
from apf_marl.world.geometry import (
    box_closest_rel,
    box_distance_rel,
    cylinder_closest_rel,
    cylinder_distance_rel,
    rotate_z,
)

__all__ = ["CYLINDER", "BOX", "U_SHAPE", "KIND_NAMES", "ObstacleField", "u_shape_boxes"]

CYLINDER, BOX, U_SHAPE = 0, 1, 2
KIND_NAMES = ("cylinder", "box", "u_shape")


def u_shape_boxes(width, depth, thickness, height) -> tuple[np.ndarray, np.ndarray]:
    """Local centres and half sizes of U-shapes' three boxes (base, +y arm, −y arm), before yaw.

    Scalars give ``(3, 3)`` arrays, arrays of k U-shapes ``(k, 3, 3)``.  The U's bounding box is
    centred at the origin, ``depth`` along x and ``width`` along y; at yaw 0 it opens toward +x:
    the base lies at the −x end, the two arms run along x.
    """
    w, d, t, h = (np.asarray(x, dtype=float) for x in (width, depth, thickness, height))
    shape = np.broadcast_shapes(w.shape, d.shape, t.shape, h.shape)
    half_t, half_w = t / 2, w / 2
    centers = np.zeros(shape + (3, 3))  # filled in place: np.stack costs more than the work here
    centers[..., 0, 0] = -d / 2 + half_t
    centers[..., 1, 0] = half_t
    centers[..., 1, 1] = half_w - half_t
    centers[..., 2, 0] = half_t
    centers[..., 2, 1] = -w / 2 + half_t
    halves = np.empty(shape + (3, 3))
    halves[..., 0, 0] = half_t
    halves[..., 0, 1] = half_w
    halves[..., :, 2] = (h / 2)[..., None]
    halves[..., 1:, 0] = ((d - t) / 2)[..., None]
    halves[..., 1:, 1] = half_t[..., None]
    return centers, halves


@dataclass
class ObstacleField:
    """All obstacles of a world.  Arrays are indexed by obstacle id unless named ``*_prim``.

    Attributes:
        kind: ``(n,)`` CYLINDER, BOX or U_SHAPE.
        center: ``(n, 3)`` centre of the bounding box in the obstacle's own frame (m).
        size: ``(n, 3)`` extents in the obstacle's frame: cylinder ``(2r, 2r, h)``, box
            ``(sx, sy, sz)``, U-shape ``(depth, width, h)``.
        thickness: ``(n,)`` wall thickness of a U-shape, 0 otherwise.
        yaw: ``(n,)`` rotation about +z (rad), 0 for cylinders.
        velocity: ``(n, 3)`` constant velocity (m/s); reflected at the world bounds.
    """

    kind: np.ndarray
    center: np.ndarray
    size: np.ndarray
    thickness: np.ndarray
    yaw: np.ndarray
    velocity: np.ndarray

    def __post_init__(self) -> None:
        self.n = int(self.kind.shape[0])
        self._moving = bool(np.any(self.velocity != 0.0))
        cyl = np.flatnonzero(self.kind == CYLINDER)
        self._cyl_owner = cyl
        self._cyl_radius = self.size[cyl, 0] / 2
        self._cyl_half_h = self.size[cyl, 2] / 2
        # Box primitives, vectorised: a box is one, a U-shape three (base, +y arm, −y arm).
        ids = np.flatnonzero(self.kind != CYLINDER)
        depth, width, height = self.size[ids, 0], self.size[ids, 1], self.size[ids, 2]
        t = self.thickness[ids]
        local_c, local_h = u_shape_boxes(width, depth, t, height)  # (k, 3, 3) each
        is_box = self.kind[ids] == BOX
        local_c[is_box, 0] = 0.0
        local_h[is_box, 0] = self.size[ids[is_box]] / 2
        keep = np.ones((ids.size, 3), dtype=bool)
        keep[is_box, 1:] = False
        yaw_k = np.broadcast_to(self.yaw[ids][:, None], keep.shape)
        self._box_offset = rotate_z(local_c, yaw_k)[keep].reshape(-1, 3)
        self._box_half = local_h[keep].reshape(-1, 3)
        self._box_yaw = yaw_k[keep]
        self._box_owner = np.broadcast_to(ids[:, None], keep.shape)[keep]
        # Pad the box primitives of each obstacle into a (n_box_obstacles, G) gather table.
        box_obs, starts, counts = np.unique(self._box_owner, return_index=True, return_counts=True)
        group = int(counts.max()) if counts.size else 1
        self._box_obs = box_obs
        j = np.arange(group)[None, :]
        self._box_gather = np.where(j < counts[:, None], starts[:, None] + j, -1)
        self._box_pad = self._box_gather < 0
        self._box_gather_ext = np.where(self._box_pad, self._box_owner.size, self._box_gather)
        self._box_cos, self._box_sin = np.cos(self._box_yaw), np.sin(self._box_yaw)
        # Column order of [cylinders, grouped boxes] → obstacle id order.
        order = np.concatenate([self._cyl_owner, self._box_obs]).astype(int)
        self._to_obstacle = np.argsort(order, kind="stable")
        self._half_extent = self._aabb_half_extent()
        self._bound_radius = np.sqrt((self._half_extent**2).sum(axis=1))
        # obstacle id → its cylinder primitive, or its row of the box gather table
        self._cyl_slot = np.full(self.n, -1)
        self._cyl_slot[cyl] = np.arange(cyl.size)
        self._box_slot = np.full(self.n, -1)
        self._box_slot[self._box_obs] = np.arange(self._box_obs.size)
        self.descriptor = self._build_descriptor()

    def _build_descriptor(self) -> np.ndarray:
        """``(n, 16)`` observation rows: one-hot kind, centre, size, thickness, yaw, velocity,
        clearance (filled per query), valid (the obstacle slot of :mod:`apf_marl.slots`)."""
        d = np.zeros((self.n, S.OBSTACLE_SLOT_SIZE))
        d[np.arange(self.n), S.OB_TYPE + self.kind] = 1.0
        d[:, S.OB_CENTER:S.OB_CENTER + 3] = self.center
        d[:, S.OB_DIMENSIONS:S.OB_DIMENSIONS + 3] = self.size
        d[:, S.OB_THICKNESS] = self.thickness
        d[:, S.OB_YAW] = wrap_angle(self.yaw)
        d[:, S.OB_VELOCITY:S.OB_VELOCITY + 3] = self.velocity
        d[:, S.OB_VALID] = 1.0
        return d

    @classmethod
    def empty(cls) -> "ObstacleField":
        z = np.zeros((0, 3))
        return cls(np.zeros(0, dtype=int), z, z.copy(), np.zeros(0), np.zeros(0), z.copy())

    def clone(self) -> "ObstacleField":
        """A field equal to this one as built, without rebuilding its tables: the arrays a world
        changes (centres, velocities, observation rows) are copied, the fixed ones shared.  The
        reset of a scenario without a generator starts every episode from one built field."""
        out = copy.copy(self)
        out.__dict__.pop("_geometry", None)
        out.__dict__.pop("_motion", None)
        out.center, out.velocity, out.descriptor = self.center.copy(), self.velocity.copy(), self.descriptor.copy()
        return out

    def copy(self) -> "ObstacleField":
        return ObstacleField(
            self.kind.copy(),
            self.center.copy(),
            self.size.copy(),
            self.thickness.copy(),
            self.yaw.copy(),
            self.velocity.copy(),
        )

    def _aabb_half_extent(self) -> np.ndarray:
        """World-axis half extents of each obstacle's bounding box (for reflection at bounds)."""
        c, s = np.abs(np.cos(self.yaw)), np.abs(np.sin(self.yaw))
        hx, hy, hz = self.size[:, 0] / 2, self.size[:, 1] / 2, self.size[:, 2] / 2
        return np.stack([c * hx + s * hy, s * hx + c * hy, hz], axis=1)

    @property
    def half_extent(self) -> np.ndarray:
        """Half extents ``(n, 3)`` of each obstacle's axis-aligned bounding box (read-only)."""
        return self._half_extent

    @property
    def bound_radius(self) -> np.ndarray:
        """Radius ``(n,)`` of each obstacle's bounding sphere about its centre (read-only)."""
        return self._bound_radius

    @property
    def moving(self) -> bool:
        """Whether any obstacle moves (fixed at construction: reflection only flips signs)."""
        return self._moving

    def advance(self, dt: float, bounds_min: np.ndarray, bounds_max: np.ndarray) -> None:
        """Move every obstacle by ``velocity · dt``, reflecting its bounding box at the bounds (not
        along an axis where the box is wider than the field: there it moves on, or stays)."""
        if not self.moving:
            return
        self.center += self.velocity * dt
        # an obstacle wider than the field along an axis does not reflect along it (motion.reflect)
        self.center, self.velocity = reflect(self.center, self.velocity, self._half_extent, bounds_min, bounds_max)
        self.descriptor[:, S.OB_CENTER:S.OB_CENTER + 3] = self.center
        self.descriptor[:, S.OB_VELOCITY:S.OB_VELOCITY + 3] = self.velocity

    def in_u_cavity(self, points: np.ndarray) -> np.ndarray:
        """Whether each point ``(P, 3)`` lies inside the cavity of a U-shape: ``(P,)``.

        The cavity is the region the three walls enclose: between the arms, in front of the
        base, behind the mouth, within the U's height.
        """
        points = np.asarray(points, dtype=float).reshape(-1, 3)
        inside = np.zeros(points.shape[0], dtype=bool)
        for i in np.flatnonzero(self.kind == U_SHAPE):
            rel = points - self.center[i]
            c, s = np.cos(self.yaw[i]), np.sin(self.yaw[i])
            lx = c * rel[:, 0] + s * rel[:, 1]
            ly = c * rel[:, 1] - s * rel[:, 0]
            depth, width, height = self.size[i]
            t = self.thickness[i]
            inside |= ((lx > -depth / 2 + t) & (lx < depth / 2) & (np.abs(ly) < width / 2 - t)
                       & (np.abs(rel[:, 2]) <= height / 2))
        return inside

    def signed_distance(
        self, points: np.ndarray, with_closest: bool = False
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """Clearance ``(N, n)`` from each point to each obstacle's surface (negative inside).

        With ``with_closest`` also the closest surface point of each obstacle, ``(N, n, 3)``.
        """
        if not with_closest:
            return self._distance_only(points), None
        n_pts = points.shape[0]
        dist = np.empty((n_pts, self.n))
        closest = np.empty((n_pts, self.n, 3))
        if self._cyl_owner.size:
            c = self.center[self._cyl_owner]
            d, q = cylinder_closest_rel(points[:, None, :] - c[None], self._cyl_radius, self._cyl_half_h)
            dist[:, self._cyl_owner] = d
            closest[:, self._cyl_owner] = q + c[None]
        if self._box_owner.size:
            centers = self.center[self._box_owner] + self._box_offset
            d, q = box_closest_rel(points[:, None, :] - centers[None], self._box_half, self._box_cos, self._box_sin)
            q = q + centers[None]
            grouped = np.where(self._box_pad[None], np.inf, d[:, self._box_gather])
            best = grouped.argmin(axis=-1)  # (N, n_box_obstacles)
            prim = self._box_gather[np.arange(self._box_obs.size)[None, :], best]
            dist[:, self._box_obs] = np.take_along_axis(d, prim, axis=1)
            closest[:, self._box_obs] = np.take_along_axis(q, prim[..., None], axis=1)
        return dist, closest

    def _distance_only(self, points: np.ndarray) -> np.ndarray:
        """Exact signed distance ``(N, n)`` of all points to all obstacles."""
        parts = []
        if self._cyl_owner.size:
            rel = points[:, None, :] - self.center[self._cyl_owner][None, :, :]
            parts.append(cylinder_distance_rel(rel, self._cyl_radius, self._cyl_half_h))
        if self._box_owner.size:
            centers = self.center[self._box_owner] + self._box_offset
            d = np.empty((points.shape[0], self._box_owner.size + 1))
            rel = points[:, None, :] - centers[None, :, :]
            d[:, :-1] = box_distance_rel(rel, self._box_half, self._box_cos, self._box_sin)
            d[:, -1] = np.inf
            parts.append(d[:, self._box_gather_ext].min(axis=-1))
        if not parts:
            return np.zeros((points.shape[0], 0))
        if len(parts) == 1:
            return parts[0][:, self._to_obstacle]
        return np.concatenate(parts, axis=1)[:, self._to_obstacle]

    def pair_distance(self, points: np.ndarray, obstacle: np.ndarray) -> np.ndarray:
        """Exact signed distance from ``points (K, 3)`` to obstacles ``obstacle (K,)``, pairwise."""
        out = np.empty(points.shape[0])
        slot = self._cyl_slot[obstacle]
        cyl = slot >= 0
        if cyl.any():
            prim = slot[cyl]
            rel = points[cyl] - self.center[obstacle[cyl]]
            out[cyl] = cylinder_distance_rel(rel, self._cyl_radius[prim], self._cyl_half_h[prim])
        box = ~cyl
        if box.any():
            prims = self._box_gather[self._box_slot[obstacle[box]]]  # (K_box, G), −1 = padding
            pad = prims < 0
            prims = np.where(pad, 0, prims)
            centers = self.center[self._box_owner[prims]] + self._box_offset[prims]
            rel = points[box][:, None, :] - centers
            d = box_distance_rel(rel, self._box_half[prims], self._box_cos[prims], self._box_sin[prims])
            out[box] = np.where(pad, np.inf, d).min(axis=1)
        return out

    def clearance_within(self, points: np.ndarray, horizon: float) -> np.ndarray:
        """Clearance ``(N, n)``: exact where an obstacle's bounding sphere comes within
        ``horizon`` of the point, elsewhere the bounding-sphere lower bound (then > horizon).

        The cheap sphere test keeps the exact query to the few nearby point–obstacle pairs.
        """
        if _jit.ENABLED:
            return compiled.clearance_within(points, float(horizon), tuple(self.geometry))
        rel = points[:, None, :] - self.center[None, :, :]
        bound = np.sqrt((rel * rel).sum(axis=-1)) - self._bound_radius
        near_p, near_o = np.nonzero(bound <= horizon)
        if near_p.size:
            bound[near_p, near_o] = self.pair_distance(points[near_p], near_o)
        return bound

    @property
    def geometry(self) -> compiled.ObstacleGeometry:
        """The field as the compiled distance kernels read it (the centres are this field's own
        array, so a moving field's kernels update them in place).  Built once and kept while the
        centre array is the same object (the numpy path's ``advance`` replaces it)."""
        g = self.__dict__.get("_geometry")
        if g is None or g.center is not self.center:
            g = self._geometry = compiled.ObstacleGeometry(
                self.center, self._bound_radius, self._cyl_slot, self._cyl_radius, self._cyl_half_h, self._box_slot,
                self._box_gather, self._box_offset, self._box_half, self._box_cos, self._box_sin)
        return g

    @property
    def motion(self) -> compiled.ObstacleMotion:
        """What the compiled step moves (:func:`apf_marl.world.compiled.advance`), kept while the
        velocity and descriptor arrays are the same objects."""
        m = self.__dict__.get("_motion")
        if m is None or m.velocity is not self.velocity or m.descriptor is not self.descriptor:
            m = self._motion = compiled.ObstacleMotion(self.moving, self.velocity, self.half_extent, self.descriptor)
        return m

    def describe(self, i: int) -> str:
        return f"{KIND_NAMES[self.kind[i]]} #{i}"
