"""What a learned policy sees: the env's observation, scaled and turned into the UAV's own frame.

The env's observation is in world coordinates and SI units (docs/observation.md), fine for a
scripted controller and poor for a neural network (a 5 km field puts positions in the
thousands). :class:`PolicyFeatures` is a fixed, parameter-free transform, so a saved policy needs
no running statistics (no ``VecNormalize``): horizontal vectors are rotated by −φ into the
heading frame (x forward, y left), lengths are divided by the sensing range ρ0, velocities by
v_max, and everything is clipped to [−5, 5]. Slots after the env's layout (the base command a
:class:`~apf_marl.training.residual.ResidualEnv` appends) pass through unchanged.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from apf_marl import _jit, _libm
from apf_marl import slots as S
from apf_marl.environment.observation import ObservationLayout
from apf_marl.scenarios.spec import Scenario
from apf_marl.training.compiled_features import OBSTACLE_FEATURES, FeatureQuery, policy_features
from apf_marl.training.course import COURSE_SLOT_SIZE, CourseView
from apf_marl.training.frames import to_heading_frame, to_heading_frame_3d
from apf_marl.training.surface import SurfaceView

__all__ = ["PolicyFeatures"]

CLIP = 5.0

BOUNDS_SIZE = 10
"""The bounds block: 4 walls × 2 (heading frame) + floor + ceiling."""


class PolicyFeatures:
    """``(N, obs_size + extra)`` raw observations → ``(N, size)`` float32 policy features.

    Per agent: goal direction (3, unit, heading frame), goal distance as ``tanh(d/ρ0)`` and
    ``min(d, ρ0)/ρ0``, normalised speed, γ/γ_max, climb rate v_z/v_max; per neighbor slot its
    relative position/ρ0 and velocity/v_max (heading frame), message, age (s) and valid flag; per
    obstacle slot the type one-hot, centre/ρ0 (heading frame), size/ρ0, thickness/ρ0, the yaw
    relative to φ as (cos, sin), velocity/v_max, clearance/ρ0 and valid flag. Invalid slots stay 0,
    and so do the ``n_neighbors`` − K slots beyond the layout's K (a swarm policy trained with 6
    neighbor slots flies a 4-UAV scenario, whose observation has 3).

    ``bounds=True`` adds what leaving the field costs (a failure like a collision): for each of
    the four walls the heading-frame vector (1 − min(d, ρ0)/ρ0)·û toward it (0 farther than ρ0,
    unit at the wall), then the floor and ceiling clearances min(d, ρ0)/ρ0.  The env's own
    observation has the position but not the bounds, and a policy without them cannot tell 500 m
    of altitude from 100 m (``baselines/rl``: policies trained without them climb out through
    the ceiling).

    ``surface=True`` adds :class:`~apf_marl.training.surface.SurfaceView`'s block after it: the
    free range along 13 rays (the field's bounds count as walls) and each obstacle slot's
    closest surface point, both in the heading frame (13 + 3·M values).

    ``course=True`` adds :class:`~apf_marl.training.course.CourseView`'s block after that: per
    neighbor slot its predicted closest approach as a threat, its urgency and the side it will
    pass on (5 values, all 0 for an empty slot or a wide miss); ``course_distance`` is its D (m,
    None: 5·L_safe).
    """

    def __init__(self, layout: ObservationLayout, scenario: Scenario, extra: int = 0,
                 n_neighbors: int | None = None, bounds: bool = False, surface: bool = False,
                 course: bool = False, course_distance: float | None = None) -> None:
        self.layout = layout
        self.extra = int(extra)
        self.bounds = bool(bounds)
        """Append the bounds block (class doc): off for policies trained before it existed."""
        self.low = np.asarray(scenario.bounds.min, dtype=np.float64)
        self.high = np.asarray(scenario.bounds.max, dtype=np.float64)
        self.n_neighbors = layout.n_neighbors if n_neighbors is None else int(n_neighbors)
        """Neighbor slots fed to the policy: the layout's, or more for a policy trained with more
        (the extra slots are empty, as when nobody more is heard; fewer would drop neighbours)."""
        if self.n_neighbors < layout.n_neighbors:
            raise ValueError(f"n_neighbors={self.n_neighbors} is fewer than the observation's "
                             f"{layout.n_neighbors} neighbor slots")
        u = scenario.uav
        self.reach = float(u.sensing_range)
        self.v_min, self.v_max = float(u.speed[0]), float(u.speed[1])
        self.gamma_max = float(max(abs(u.flight_path_angle[0]), abs(u.flight_path_angle[1])))
        m = layout.message_size
        self.neighbor_size = 6 + m + 2
        self.obstacle_size = OBSTACLE_FEATURES
        self.bounds_size = BOUNDS_SIZE if self.bounds else 0
        self.surface = SurfaceView(layout, self.low, self.high, self.reach) if surface else None
        """The range rays and closest points (class doc), or None."""
        self.surface_size = self.surface.size if self.surface is not None else 0
        if course_distance is not None and not course:
            raise ValueError("course_distance applies with course=True only")
        self.course = CourseView(layout, self.n_neighbors, u.safe_distance, course_distance) if course else None
        """Each neighbor slot's predicted closest approach (class doc), or None."""
        self.course_size = self.course.size if self.course is not None else 0
        self.per_neighbor = self.neighbor_size + (COURSE_SLOT_SIZE if course else 0)
        """Inputs per fed neighbor slot, over every block (how a saved policy's slot count is read)."""
        self.size = (8 + self.n_neighbors * self.neighbor_size + layout.n_obstacles * self.obstacle_size
                     + self.bounds_size + self.surface_size + self.course_size + self.extra)

    def _bounds_block(self, position: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
        """The four walls as proximity vectors in the heading frame, then floor and ceiling
        clearances (class doc)."""
        gap = np.stack([position[:, 0] - self.low[0], self.high[0] - position[:, 0],
                        position[:, 1] - self.low[1], self.high[1] - position[:, 1]], axis=1)
        toward = np.array([[-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0]])  # world direction to each wall
        near = 1.0 - np.minimum(np.maximum(gap, 0.0), self.reach) / self.reach
        walls = to_heading_frame(toward[None, :, :] * near[..., None], cos[:, None], sin[:, None])
        floor = np.minimum(np.maximum(position[:, 2] - self.low[2], 0.0), self.reach) / self.reach
        ceiling = np.minimum(np.maximum(self.high[2] - position[:, 2], 0.0), self.reach) / self.reach
        return np.concatenate([walls.reshape(len(position), -1), floor[:, None], ceiling[:, None]], axis=1)

    @property
    def space(self) -> spaces.Box:
        return spaces.Box(-CLIP, CLIP, (self.size,), dtype=np.float32)

    def record(self) -> dict[str, int]:
        """What these features feed a policy (a run's ``policy_inputs.json``): its neighbor and
        obstacle slots and the size of its input vector."""
        return {"neighbor_slots": self.n_neighbors, "obstacle_slots": self.layout.n_obstacles, "size": self.size}

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)
        single = obs.ndim == 1
        if single:
            obs = obs[None]
        L = self.layout
        if obs.shape[1] != L.size + self.extra:
            raise ValueError(f"observation has {obs.shape[1]} slots, expected {L.size + self.extra}")
        parts = self._compiled_blocks(obs) if _jit.ENABLED else self._blocks(obs)
        if self.surface is not None:
            parts.append(self.surface(obs))
        if self.course is not None:
            parts.append(self.course(obs))
        if self.extra:
            parts.append(obs[:, L.size :])
        out = np.clip(np.concatenate(parts, axis=1), -CLIP, CLIP).astype(np.float32)
        return out[0] if single else out

    def _compiled_blocks(self, obs: np.ndarray) -> list[np.ndarray]:
        """The own, neighbour, obstacle and bounds blocks as one array, from the kernel of
        :mod:`apf_marl.training.compiled_features`."""
        L = self.layout
        head = self.size - self.surface_size - self.course_size - self.extra
        query = FeatureQuery(np.ascontiguousarray(obs), self.reach, self.v_min, max(self.v_max - self.v_min, 1e-9),
                             self.v_max, max(self.gamma_max, 1e-9), L.n_neighbors, L.neighbor_size, L.message_size,
                             self.n_neighbors, L.n_obstacles, self.bounds, self.low, self.high, head)
        return [policy_features(tuple(query))]

    def _blocks(self, obs: np.ndarray) -> list[np.ndarray]:
        """The own, neighbour, obstacle and bounds blocks in numpy (the compiled kernel's reference)."""
        L = self.layout
        n = obs.shape[0]
        heading = obs[:, S.HEADING]
        cos, sin = np.cos(heading), np.sin(heading)
        goal = obs[:, S.GOAL_VECTOR:S.GOAL_VECTOR + 3]
        dist = obs[:, S.GOAL_DISTANCE]
        unit = goal / np.maximum(dist, 1e-9)[:, None]
        unit_xy = to_heading_frame(unit[:, :2], cos, sin)
        span = max(self.v_max - self.v_min, 1e-9)
        parts = [
            unit_xy,
            unit[:, 2:3],
            _libm.tanh(dist / self.reach)[:, None],
            (np.minimum(dist, self.reach) / self.reach)[:, None],
            (2.0 * (obs[:, S.SPEED] - self.v_min) / span - 1.0)[:, None],
            (obs[:, S.GAMMA] / max(self.gamma_max, 1e-9))[:, None],
            (obs[:, S.VELOCITY + 2] / self.v_max)[:, None],
        ]
        K = L.n_neighbors
        if K:
            m = L.message_size
            nb = obs[:, L.neighbor_slice].reshape(n, K, L.neighbor_size)
            c, s = cos[:, None], sin[:, None]
            rel = to_heading_frame_3d(nb[..., S.NB_POSITION:S.NB_POSITION + 3], c, s, self.reach)
            vel = to_heading_frame_3d(nb[..., S.NB_VELOCITY:S.NB_VELOCITY + 3], c, s, self.v_max)
            age, valid = S.nb_age(m), S.nb_valid(m)
            message = nb[..., S.NB_MESSAGE:S.NB_MESSAGE + m]
            block = np.concatenate([rel, vel, message, nb[..., age:age + 1], nb[..., valid:valid + 1]], axis=-1)
            parts.append((block * nb[..., valid:valid + 1]).reshape(n, -1))
        if self.n_neighbors > K:
            parts.append(np.zeros((n, (self.n_neighbors - K) * self.neighbor_size)))
        M = L.n_obstacles
        if M:
            ob = obs[:, L.obstacle_slice].reshape(n, M, S.OBSTACLE_SLOT_SIZE)
            c, s = cos[:, None], sin[:, None]
            centre = to_heading_frame_3d(ob[..., S.OB_CENTER:S.OB_CENTER + 3], c, s, self.reach)
            rel_yaw = ob[..., S.OB_YAW] - heading[:, None]
            vel = to_heading_frame_3d(ob[..., S.OB_VELOCITY:S.OB_VELOCITY + 3], c, s, self.v_max)
            valid = ob[..., S.OB_VALID:S.OB_VALID + 1]
            block = np.concatenate(
                [
                    ob[..., S.OB_TYPE:S.OB_TYPE + 3],
                    centre,
                    ob[..., S.OB_DIMENSIONS:S.OB_DIMENSIONS + 3] / self.reach,
                    ob[..., S.OB_THICKNESS:S.OB_THICKNESS + 1] / self.reach,
                    np.cos(rel_yaw)[..., None],
                    np.sin(rel_yaw)[..., None],
                    vel,
                    ob[..., S.OB_CLEARANCE:S.OB_CLEARANCE + 1] / self.reach,
                    valid,
                ],
                axis=-1,
            )
            parts.append((block * valid).reshape(n, -1))
        if self.bounds:
            parts.append(self._bounds_block(obs[:, S.POSITION:S.POSITION + 3], cos, sin))
        return parts
