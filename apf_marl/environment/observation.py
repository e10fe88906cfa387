"""Fixed-layout observation vector: what one UAV knows, encoded for every UAV at once.

Layout (float32, world frame, SI units; see docs/observation.md for the slot table):

    own        x, y, z, vx, vy, vz, speed, heading φ, flight-path angle γ          (9)
    goal       goal − position (3), distance to goal                              (4)
    K × neighbor (nearest first by last received position):
               rel. position (3), velocity (3), message (m), age, valid           (8 + m)
    M × obstacle (nearest sensed first by clearance):
               type one-hot [cylinder, box, u_shape] (3), rel. centre (3),
               size (3), thickness, yaw, velocity (3), clearance, valid           (16)

Invalid neighbor and obstacle slots are all zeros.  Positions of neighbors come from their last
received broadcast (delayed and possibly stale: the ``age`` slot says by how much); obstacles are
sensed exactly within the sensing range.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from gymnasium import spaces

from apf_marl import _jit
from apf_marl import slots as S
from apf_marl.environment import compiled as compiled_env
from apf_marl.world.link import smallest
from apf_marl.world.world import World

__all__ = ["ObservationLayout", "ObservationRanges", "decode", "fields", "split"]

OWN_FIELDS, GOAL_FIELDS, OBSTACLE_FIELDS = S.OWN_FIELDS, S.GOAL_FIELDS, S.OBSTACLE_FIELDS


@dataclass(frozen=True)
class ObservationRanges:
    """Finite bounds of every slot, from a scenario (docs/observation.md, "Bounds").

    A UAV's observation can leave its field by one step at most (the step that ends it), so
    positions get a margin of ``reach`` = (v_max + W)·dt + radius, W the wind's bound
    (``WindSpec.max_speed``); velocities are bounded by v_max + W; obstacle slots by twice the
    field's diagonal E (centre offsets, sizes) and the sensing range (clearance in
    [−E, sensing range]).  Observations are clipped into these bounds; only a pathological
    scenario (an obstacle larger than 2E, or centred far outside the field) has values that the
    clip changes."""

    position_low: tuple[float, float, float]
    position_high: tuple[float, float, float]
    offset: tuple[float, float, float]  # |goal − position| and |neighbor − position| per axis
    velocity: float  # |ground velocity| per axis (own and neighbors)
    speed: tuple[float, float]
    max_age: float
    obstacle_extent: float  # |obstacle centre − position| per axis, sizes and thickness
    obstacle_speed: float
    sensing_range: float
    goal_speed: float  # |goal velocity| per axis: the largest of v_max and the goals' speeds
    reach: float  # how far one step can take a UAV out of the field: velocity·dt + radius

    @classmethod
    def from_scenario(cls, s: Any) -> "ObservationRanges":
        lo, hi = np.asarray(s.bounds.min, dtype=float), np.asarray(s.bounds.max, dtype=float)
        extent = hi - lo
        diagonal = float(np.sqrt((extent * extent).sum()))
        velocity = float(s.uav.speed[1]) + s.wind.max_speed()
        reach = velocity * s.dt + float(s.uav.radius)
        def speed_of(velocity: Any, motion: Any) -> float:
            return float(motion.speed) if motion is not None else float(np.sqrt(np.square(velocity).sum()))

        speeds = [speed_of(o.velocity, o.motion) for o in (s.obstacles or [])]
        goal_speeds = [speed_of(a.goal_velocity, a.goal_motion) for a in (s.agents or [])]
        return cls(
            position_low=tuple((lo - reach).tolist()), position_high=tuple((hi + reach).tolist()),
            offset=tuple((extent + 2.0 * reach).tolist()), velocity=velocity, speed=tuple(map(float, s.uav.speed)),
            max_age=float(s.link.max_age), obstacle_extent=2.0 * diagonal,
            obstacle_speed=max(speeds + [float(s.uav.speed[1])]), sensing_range=float(s.uav.sensing_range),
            reach=reach, goal_speed=max(goal_speeds + [float(s.uav.speed[1])]),
        )


@dataclass(frozen=True)
class ObservationLayout:
    """Slot counts of one scenario's observation vector; the offsets inside each block are
    :mod:`apf_marl.slots`'s."""

    n_neighbors: int
    n_obstacles: int
    message_size: int
    gamma_bounds: tuple[float, float] = (-np.pi / 2, np.pi / 2)
    ranges: ObservationRanges | None = None
    """Finite bounds (and the clip into them) from the scenario; ``None``: unbounded slots, no clip."""

    @cached_property
    def neighbor_size(self) -> int:
        return S.NB_FIXED_SIZE + self.message_size

    @cached_property
    def own_slice(self) -> slice:
        return slice(0, S.OWN_SIZE)

    @cached_property
    def goal_slice(self) -> slice:
        return slice(S.OWN_SIZE, S.NEIGHBORS_START)

    @cached_property
    def neighbor_slice(self) -> slice:
        return slice(S.NEIGHBORS_START, S.NEIGHBORS_START + self.n_neighbors * self.neighbor_size)

    @cached_property
    def obstacle_slice(self) -> slice:
        start = self.neighbor_slice.stop
        return slice(start, start + self.n_obstacles * S.OBSTACLE_SLOT_SIZE)

    @cached_property
    def size(self) -> int:
        return self.obstacle_slice.stop

    def neighbor_fields(self) -> tuple[str, ...]:
        msg = tuple(f"message_{k}" for k in range(self.message_size))
        return ("dx", "dy", "dz", "vx", "vy", "vz", *msg, "age", "valid")

    def slot_names(self) -> list[str]:
        """Name of every slot, in order (``neighbor_0.dx``, ``obstacle_3.yaw``, ...)."""
        names = list(OWN_FIELDS) + list(GOAL_FIELDS)
        for k in range(self.n_neighbors):
            names += [f"neighbor_{k}.{f}" for f in self.neighbor_fields()]
        for k in range(self.n_obstacles):
            names += [f"obstacle_{k}.{f}" for f in OBSTACLE_FIELDS]
        return names

    @cached_property
    def _bounds(self) -> tuple[np.ndarray, np.ndarray]:
        if self.ranges is not None:
            return self._finite_bounds(self.ranges)
        inf = np.inf
        lo, hi = [], []
        own_lo = [-inf] * 6 + [0.0, -np.pi, self.gamma_bounds[0]]
        own_hi = [inf] * 6 + [inf, np.pi, self.gamma_bounds[1]]
        lo += own_lo + [-inf, -inf, -inf, 0.0] + [-inf] * 3
        hi += own_hi + [inf, inf, inf, inf] + [inf] * 3
        m = self.message_size
        lo += ([-inf] * 6 + [-1.0] * m + [0.0, 0.0]) * self.n_neighbors
        hi += ([inf] * 6 + [1.0] * m + [inf, 1.0]) * self.n_neighbors
        lo += ([0.0] * 3 + [-inf] * 3 + [0.0] * 4 + [-np.pi] + [-inf] * 4 + [0.0]) * self.n_obstacles
        hi += ([1.0] * 3 + [inf] * 6 + [inf, np.pi] + [inf] * 4 + [1.0]) * self.n_obstacles
        return np.array(lo, dtype=np.float32), np.array(hi, dtype=np.float32)

    def _finite_bounds(self, r: ObservationRanges) -> tuple[np.ndarray, np.ndarray]:
        """The bounds of :class:`ObservationRanges`, slot by slot (the order of :mod:`apf_marl.slots`)."""
        v, pi = r.velocity, np.pi
        g0, g1 = self.gamma_bounds
        own_lo = [*r.position_low, -v, -v, -v, r.speed[0], -pi, g0]
        own_hi = [*r.position_high, v, v, v, r.speed[1], pi, g1]
        offset = list(r.offset)
        gv = r.goal_speed
        goal_lo = [-x for x in offset] + [0.0] + [-gv] * 3
        goal_hi = offset + [float(np.sqrt(np.square(offset).sum()))] + [gv] * 3
        m = self.message_size
        nb_lo = [-x for x in offset] + [-v] * 3 + [-1.0] * m + [0.0, 0.0]
        nb_hi = offset + [v] * 3 + [1.0] * m + [r.max_age, 1.0]
        e, w = r.obstacle_extent, r.obstacle_speed
        ob_lo = [0.0] * 3 + [-e] * 3 + [0.0] * 4 + [-pi] + [-w] * 3 + [-e, 0.0]
        ob_hi = [1.0] * 3 + [e] * 3 + [e] * 4 + [pi] + [w] * 3 + [r.sensing_range, 1.0]
        lo = own_lo + goal_lo + nb_lo * self.n_neighbors + ob_lo * self.n_obstacles
        hi = own_hi + goal_hi + nb_hi * self.n_neighbors + ob_hi * self.n_obstacles
        return np.array(lo, dtype=np.float32), np.array(hi, dtype=np.float32)

    def space(self) -> spaces.Box:
        lo, hi = self._bounds
        return spaces.Box(lo, hi, dtype=np.float32)

    def encode(self, world: World, sensing_range: float) -> np.ndarray:
        """``(N, size)`` float32 observations of every UAV of ``world`` (ended ones included)."""
        n, K, M = world.n, self.n_neighbors, self.n_obstacles
        pos = world.position
        low, high = self._clip_bounds
        if _jit.ENABLED:
            link, obs = world.link, world.obstacles
            return compiled_env.observations(
                compiled_env.OwnState(pos, world.velocity, world.speed, world.heading, world.gamma, world.goal,
                                      world.goal_velocity),
                compiled_env.LinkView(link._ring, link.pair_step, link.live_until, link.latest, link.history,
                                      world.steps, link.max_age_steps, link.dt),
                compiled_env.SlotSettings(K, M, float(sensing_range), low, high),
                compiled_env.ObstacleView(obs.n > 0, world.clearance, obs.descriptor),
            )
        to_goal = world.goal - pos
        parts = [
            pos,
            world.velocity,
            world.speed[:, None],
            world.heading[:, None],
            world.gamma[:, None],
            to_goal,
            np.sqrt((to_goal * to_goal).sum(axis=1))[:, None],
            world.goal_velocity,
        ]
        rows = np.arange(n)[:, None]
        if K:
            parts.append(world.link.neighbor_block(world.steps, pos, K).reshape(n, -1))
        if M:
            obs = world.obstacles
            if obs.n:
                sensed = np.where(world.clearance <= sensing_range, world.clearance, np.inf)
                pick, ok = smallest(sensed, M)
                block = obs.descriptor[pick]  # (n, M, 16)
                block[..., S.OB_CENTER:S.OB_CENTER + 3] -= pos[:, None, :]
                block[..., S.OB_CLEARANCE] = world.clearance[rows, pick]
                block[~ok] = 0.0
                parts.append(block.reshape(n, -1))
            else:
                parts.append(np.zeros((n, M * S.OBSTACLE_SLOT_SIZE)))
        out = np.concatenate(parts, axis=1, dtype=np.float32)
        return np.clip(out, low, high, out=out) if low.size else out

    @cached_property
    def _clip_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The float32 bounds :meth:`encode` clips into (empty without :attr:`ranges`)."""
        if self.ranges is None:
            return np.zeros(0, dtype=np.float32), np.zeros(0, dtype=np.float32)
        return self._bounds


def decode(obs: np.ndarray, layout: ObservationLayout) -> dict[str, Any]:
    """Named fields of one observation ``(size,)`` or a batch ``(..., size)``."""
    own, goal, nb, ob = split(obs, layout)
    m = layout.message_size
    ob_valid = ob[..., S.OB_VALID] > 0.5
    return fields(own, goal, nb, ob, m, nb[..., S.nb_valid(m)] > 0.5, ob_valid,
                  np.where(ob_valid, ob[..., S.OB_TYPE:S.OB_TYPE + 3].argmax(axis=-1), -1))


def split(obs: np.ndarray, layout: ObservationLayout) -> tuple[np.ndarray, ...]:
    """Views of the own ``(..., 9)``, goal ``(..., 4)``, neighbor ``(..., K, 8 + m)`` and obstacle
    ``(..., M, 16)`` parts of observations ``(..., size)``."""
    obs = np.asarray(obs)
    lead = obs.shape[:-1]
    nb = obs[..., layout.neighbor_slice].reshape(*lead, layout.n_neighbors, layout.neighbor_size)
    ob = obs[..., layout.obstacle_slice].reshape(*lead, layout.n_obstacles, S.OBSTACLE_SLOT_SIZE)
    return obs[..., layout.own_slice], obs[..., layout.goal_slice], nb, ob


def fields(
    own: np.ndarray, goal: np.ndarray, nb: np.ndarray, ob: np.ndarray, m: int, nb_valid: np.ndarray,
    ob_valid: np.ndarray, ob_type: np.ndarray,
) -> dict[str, Any]:
    """:func:`decode`'s dict from the :func:`split` views and the three fields it computes: the
    neighbor and obstacle valid flags and the obstacle type (−1: invalid slot)."""
    goal_at = S.GOAL_VECTOR - S.OWN_SIZE  # the goal view starts after the own block
    return {
        "position": own[..., S.POSITION:S.POSITION + 3],
        "velocity": own[..., S.VELOCITY:S.VELOCITY + 3],
        "speed": own[..., S.SPEED],
        "heading": own[..., S.HEADING],
        "gamma": own[..., S.GAMMA],
        "goal_vector": goal[..., goal_at:goal_at + 3],
        "goal_distance": goal[..., S.GOAL_DISTANCE - S.OWN_SIZE],
        "goal_velocity": goal[..., S.GOAL_VELOCITY - S.OWN_SIZE:S.GOAL_VELOCITY - S.OWN_SIZE + 3],
        "neighbors": {
            "rel_position": nb[..., S.NB_POSITION:S.NB_POSITION + 3],
            "velocity": nb[..., S.NB_VELOCITY:S.NB_VELOCITY + 3],
            "message": nb[..., S.NB_MESSAGE:S.NB_MESSAGE + m],
            "age": nb[..., S.nb_age(m)],
            "valid": nb_valid,
        },
        "obstacles": {
            "type": ob_type,
            "rel_center": ob[..., S.OB_CENTER:S.OB_CENTER + 3],
            "size": ob[..., S.OB_DIMENSIONS:S.OB_DIMENSIONS + 3],
            "thickness": ob[..., S.OB_THICKNESS],
            "yaw": ob[..., S.OB_YAW],
            "velocity": ob[..., S.OB_VELOCITY:S.OB_VELOCITY + 3],
            "clearance": ob[..., S.OB_CLEARANCE],
            "valid": ob_valid,
        },
    }
