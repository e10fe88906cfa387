"""What a controller rebuilds from a batch of observations: own state, neighbors, obstacles.

Everything here reads only the observation vector (see docs/observation.md), for all agents at
once: arrays have a leading agent axis.  Positions are relative to the observing UAV (it sits at
the origin), world frame, metres.
"""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import fields as dataclass_fields

import numpy as np

from apf_marl import _jit
from apf_marl._fast import stack_last
from apf_marl.controllers import compiled
from apf_marl.environment.observation import ObservationLayout, decode, fields, split
from apf_marl.world.geometry import box_closest_rel, box_distance_rel, cylinder_closest_rel, cylinder_distance_rel
from apf_marl.world.obstacles import BOX, CYLINDER, U_SHAPE, u_shape_boxes

__all__ = ["Perception", "SlotGeometry", "dead_reckoning"]

# stand-ins for the tables of shapes that were not sensed (the kernels then never read them)
_NO_BOXES = (np.zeros((1, 1, 3), dtype=bool), np.zeros((1, 1, 3, 3)), np.zeros((1, 1, 3, 3)),
             np.zeros((1, 1, 1)), np.zeros((1, 1, 1)))
_NO_SLOTS = (np.zeros((1, 1, 3)), np.zeros((1, 1)), np.zeros((1, 1)), np.zeros((1, 1), dtype=bool))
_NO_VELOCITY = np.zeros((1, 1, 3))


def dead_reckoning(rel_position: np.ndarray, velocity: np.ndarray, age: np.ndarray) -> np.ndarray:
    """Neighbor positions compensated for link latency and loss (seed 000 §2.1).

    ξ_j(t) = ξ_j(t − t_delay) + ξ̇_j(t − t_delay) · t_delay, with t_delay the packet's age (for a
    lost packet, the time since the last received update).
    """
    return rel_position + velocity * age[..., None]


class SlotGeometry:
    """The obstacles of each agent's obstacle slots, rebuilt exactly from the observation.

    Every slot is evaluated as a cylinder and as up to three boxes (a box uses the first, a
    U-shape all three); the slot's type selects the answer.  Shapes ``(N, M)``.
    """

    def __init__(self, obstacles: dict[str, np.ndarray]) -> None:
        kind = obstacles["type"]
        self.valid = obstacles["valid"]
        self.kind = kind
        self.any = bool(self.valid.any())
        self.has_box = False
        if not self.any:  # nothing sensed: every query answers "far away" without work
            return
        self.center = obstacles["rel_center"].astype(float)  # (N, M, 3)
        size = obstacles["size"].astype(float)
        self.velocity = obstacles["velocity"].astype(float)
        self.is_cyl = self.valid & (kind == CYLINDER)
        yaw = obstacles["yaw"].astype(float)
        self.cyl_radius = size[..., 0] / 2
        self.half_height = size[..., 2] / 2
        # boxes and U-shapes: most steps of a cylinder field sense none, and skip all box work
        self.has_box = bool((self.valid & ((kind == BOX) | (kind == U_SHAPE))).any())
        if not self.has_box:
            return
        local_c, local_h = u_shape_boxes(size[..., 1], size[..., 0], obstacles["thickness"].astype(float), size[..., 2])
        is_box = kind == BOX
        local_c[is_box] = 0.0
        local_h[is_box, 0] = size[is_box] / 2
        self.box_used = np.ones(kind.shape + (3,), dtype=bool)
        self.box_used[is_box, 1:] = False
        self.box_used &= (self.valid & ((kind == BOX) | (kind == U_SHAPE)))[..., None]
        c, s = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
        self.box_cos, self.box_sin = c, s
        # box centres relative to the slot centre, rotated by the slot's yaw: (N, M, 3, 3)
        self.box_offset = stack_last(
            c * local_c[..., 0] - s * local_c[..., 1], s * local_c[..., 0] + c * local_c[..., 1], local_c[..., 2]
        )
        self.box_half = local_h

    def take(self, rows: np.ndarray) -> "SlotGeometry":
        """The slots of the agents ``rows`` (an index array): every per-agent table sliced, the
        flags kept, so that each query answers for those agents exactly as on the whole batch."""
        sub = object.__new__(SlotGeometry)
        for name, value in vars(self).items():
            setattr(sub, name, value[rows] if isinstance(value, np.ndarray) else value)
        return sub

    def kernel_tables(self) -> compiled.SlotTables:
        """The slots as :mod:`apf_marl.controllers.compiled` reads them (with nothing sensed,
        every slot is invalid and the kernels answer inf as :meth:`distance` does)."""
        if not self.any:
            return compiled.SlotTables(*_NO_SLOTS, self.valid, *_NO_BOXES, _NO_VELOCITY)
        boxes = ((self.box_used, self.box_offset, self.box_half, self.box_cos, self.box_sin)
                 if self.has_box else _NO_BOXES)
        return compiled.SlotTables(self.center, self.cyl_radius, self.half_height, self.is_cyl, self.valid, *boxes,
                                   self.velocity)

    def _half_extents(self) -> np.ndarray:
        """Half sizes of each slot's bounding box in its own frame, ``(N, M, 3)``."""
        cyl_half = np.stack([self.cyl_radius, self.cyl_radius, self.half_height], axis=-1)
        if not self.has_box:
            return cyl_half
        u_half = np.stack([self.box_half[..., 1, 0] + self.box_half[..., 0, 0], self.box_half[..., 0, 1],
                           self.box_half[..., 0, 2]], axis=-1)
        box_half = np.where((self.kind == U_SHAPE)[..., None], u_half, self.box_half[..., 0, :])
        return np.where(self.is_cyl[..., None], cyl_half, box_half)

    def bounding_radius(self) -> np.ndarray:
        """Half the diagonal of each slot's bounding box, ``(N, M)``."""
        half = self._half_extents()
        return np.sqrt((half * half).sum(axis=-1))

    def horizontal_radius(self) -> np.ndarray:
        """Radius of each slot's circumscribed circle in the horizontal plane, ``(N, M)``: a
        cylinder's own radius, half the diagonal of a box's or U-shape's footprint."""
        half = self._half_extents()[..., :2]
        return np.where(self.is_cyl, self.cyl_radius, np.sqrt((half * half).sum(axis=-1)))

    def distance(self, points: np.ndarray, times: np.ndarray | None = None) -> np.ndarray:
        """Signed distance from points ``(N, S, 3)`` (relative to each agent) to its slots: ``(N, S, M)``.

        With ``times (S,)`` point j is compared with each slot moved on by its velocity to
        ``times[j]`` (centre + velocity · time): a path predicted against moving obstacles."""
        if not self.any:
            return np.full(points.shape[:2] + self.valid.shape[1:], np.inf)
        if _jit.ENABLED:
            if times is not None:
                return compiled.slot_distance_moving(points, times, tuple(self.kernel_tables()))
            return compiled.slot_distance(points, tuple(self.kernel_tables()))
        center = self.center[:, None, :, :]  # (N, 1, M, 3)
        if times is not None:
            center = center + self.velocity[:, None, :, :] * times[None, :, None, None]
        rel = points[:, :, None, :] - center  # (N, S, M, 3)
        d = cylinder_distance_rel(rel, self.cyl_radius[:, None], self.half_height[:, None])
        if self.has_box:
            rel_b = rel[..., None, :] - self.box_offset[:, None]  # (N, S, M, 3, 3)
            d_box = box_distance_rel(rel_b, self.box_half[:, None], self.box_cos[:, None], self.box_sin[:, None])
            d_box = np.where(self.box_used[:, None], d_box, np.inf).min(axis=-1)
            d = np.where(self.is_cyl[:, None], d, d_box)
        return np.where(self.valid[:, None], d, np.inf)

    def closest(self) -> tuple[np.ndarray, np.ndarray]:
        """Clearance ``(N, M)`` of each agent to its slots, and the closest surface points
        ``(N, M, 3)`` relative to the agent (inf / 0 for invalid slots)."""
        if not self.any:
            return np.full(self.valid.shape, np.inf), np.zeros(self.valid.shape + (3,))
        if _jit.ENABLED:
            return compiled.slot_closest(tuple(self.kernel_tables()))
        rel = -self.center  # the agent sits at the origin
        d, q = cylinder_closest_rel(rel, self.cyl_radius, self.half_height)
        if self.has_box:
            rel_b = rel[..., None, :] - self.box_offset
            d_box, q_box = box_closest_rel(rel_b, self.box_half, self.box_cos, self.box_sin)
            d_box = np.where(self.box_used, d_box, np.inf)
            q_box = q_box + self.box_offset
            # the nearest of the three boxes, first one on ties (an argmin without its dispatch cost)
            take1 = d_box[..., 1] < d_box[..., 0]
            d01 = np.where(take1, d_box[..., 1], d_box[..., 0])
            take2 = d_box[..., 2] < d01
            q01 = np.where(take1[..., None], q_box[..., 1, :], q_box[..., 0, :])
            q_box = np.where(take2[..., None], q_box[..., 2, :], q01)
            d = np.where(self.is_cyl, d, np.where(take2, d_box[..., 2], d01))
            q = np.where(self.is_cyl[..., None], q, q_box)
        return np.where(self.valid, d, np.inf), np.where(self.valid[..., None], q + self.center, 0.0)


@dataclass
class Perception:
    """One step's observations of N agents, decoded and with neighbors dead-reckoned."""

    position: np.ndarray  # (N, 3) absolute
    velocity: np.ndarray  # (N, 3)
    speed: np.ndarray
    heading: np.ndarray
    gamma: np.ndarray
    goal: np.ndarray  # (N, 3) relative
    goal_distance: np.ndarray
    goal_velocity: np.ndarray  # (N, 3) the goal's velocity (a moving target; 0 for a fixed goal)
    nb_position: np.ndarray  # (N, K, 3) relative, latency-compensated
    nb_velocity: np.ndarray
    nb_message: np.ndarray  # (N, K, m)
    nb_age: np.ndarray
    nb_valid: np.ndarray
    obstacles: SlotGeometry

    def take(self, rows: np.ndarray) -> "Perception":
        """The perception of the agents ``rows`` (an index array) alone."""
        return Perception(**{f.name: getattr(self, f.name).take(rows) if f.name == "obstacles"
                             else getattr(self, f.name)[rows] for f in dataclass_fields(self)})

    @classmethod
    def from_batch(cls, obs: np.ndarray, layout: ObservationLayout, compensate: bool = True) -> "Perception":
        obs = np.asarray(obs, dtype=np.float64)
        if _jit.ENABLED:
            own, goal, nb_view, ob_view = split(obs, layout)
            rel, nb_valid, ob_valid, kind = compiled.perceive(nb_view, ob_view, layout.message_size, compensate)
            f = fields(own, goal, nb_view, ob_view, layout.message_size, nb_valid, ob_valid, kind)
            nb = f["neighbors"]
        else:
            f = decode(obs, layout)
            nb = f["neighbors"]
            rel = nb["rel_position"]
            if compensate:
                rel = dead_reckoning(rel, nb["velocity"], nb["age"])
        return cls(
            position=f["position"],
            velocity=f["velocity"],
            speed=f["speed"],
            heading=f["heading"],
            gamma=f["gamma"],
            goal=f["goal_vector"],
            goal_distance=f["goal_distance"],
            goal_velocity=f["goal_velocity"],
            nb_position=rel,
            nb_velocity=nb["velocity"],
            nb_message=nb["message"],
            nb_age=nb["age"],
            nb_valid=nb["valid"],
            obstacles=SlotGeometry(f["obstacles"]),
        )
