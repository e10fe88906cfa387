"""Each heard neighbour's predicted closest approach, as inputs of a learned policy (a project addition).

A neighbour slot carries the neighbour's last received position and ground velocity
(docs/observation.md). Whether the two UAVs are on a collision course is a product of both —
the closest point of approach of their straight-line motion, t* = clip(−r·v/|v|², 0, T) and
d* = |r + v t*| (:func:`~apf_marl.training.closing.closest_approach`, the conflict test of air
traffic control) — which a small MLP has to learn from the raw slots. The shipped swarm policies
barely steer on such a course (``examples/collision_course_response.py``), so this block hands
them the answer, per neighbour slot, from the observation alone (the link's view, not the
world's):

* r: the slot's relative position, dead-reckoned over the packet's age at its reported velocity
  (the neighbour's position now if it held its course; seed 000 §2.1 compensates the delay the
  same way), and v: its velocity less the UAV's own;
* ``threat`` = max(0, 1 − d*/D), 1 on an exact collision course and 0 for a miss of D or more;
* ``threat · (1 − t*/T)``, higher the sooner the closest approach comes;
* ``threat · (r + v t*)/d*``, the direction in which the neighbour will pass at its closest, in
  the heading frame (zero for a head-on course, where there is no side yet).

D = ``COURSE_DISTANCE_FACTOR`` · L_safe unless a run sets ``course_distance``, and
T = ``COURSE_HORIZON``. Empty slots, and the slots beyond the layout's that a policy trained with
more neighbours is fed, are all zero, the same as a neighbour that passes wide.
"""

from __future__ import annotations

import numpy as np

from apf_marl import slots as S
from apf_marl.controllers.perception import dead_reckoning
from apf_marl.environment.observation import ObservationLayout
from apf_marl.training.closing import closest_approach
from apf_marl.training.frames import to_heading_frame

__all__ = ["COURSE_DISTANCE_FACTOR", "COURSE_HORIZON", "COURSE_SLOT_SIZE", "CourseView"]

COURSE_HORIZON = 10.0
"""T, s: how far ahead the closest approach is looked for (400 m of closing at twice 20 m/s)."""

COURSE_DISTANCE_FACTOR = 5.0
"""D / L_safe: a predicted miss below D counts as a threat (50 m at the seed-000 L_safe of 10 m)."""

COURSE_SLOT_SIZE = 5
"""Per neighbour slot: threat, threat·urgency, threat·direction (3)."""


class CourseView:
    """``(N, D)`` float64 raw observations → ``(N, n_neighbors · 5)`` collision-course block
    (module doc). ``safe_distance``: the scenario's L_safe, m; ``distance``: D, m (None:
    ``COURSE_DISTANCE_FACTOR`` · L_safe)."""

    def __init__(self, layout: ObservationLayout, n_neighbors: int, safe_distance: float,
                 distance: float | None = None) -> None:
        if n_neighbors < layout.n_neighbors:
            raise ValueError(f"n_neighbors={n_neighbors} is fewer than the observation's "
                             f"{layout.n_neighbors} neighbor slots")
        self.layout = layout
        self.n_neighbors = int(n_neighbors)
        self.horizon = COURSE_HORIZON
        if distance is not None and not distance > 0.0:
            raise ValueError(f"course distance must be > 0 m, got {distance!r}")
        self.distance = COURSE_DISTANCE_FACTOR * float(safe_distance) if distance is None else float(distance)
        self.size = self.n_neighbors * COURSE_SLOT_SIZE

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        L = self.layout
        n, K = obs.shape[0], L.n_neighbors
        out = np.zeros((n, self.n_neighbors, COURSE_SLOT_SIZE))
        if K:
            m = L.message_size
            nb = obs[:, L.neighbor_slice].reshape(n, K, L.neighbor_size)
            velocity = nb[..., S.NB_VELOCITY:S.NB_VELOCITY + 3]
            age = nb[..., S.nb_age(m)]
            valid = nb[..., S.nb_valid(m)] > 0.5
            rel = dead_reckoning(nb[..., S.NB_POSITION:S.NB_POSITION + 3], velocity, age)
            closing = velocity - obs[:, None, S.VELOCITY:S.VELOCITY + 3]
            t, offset = closest_approach(rel, closing, self.horizon)
            miss = np.sqrt(np.square(offset).sum(axis=-1))
            threat = np.where(valid, np.clip(1.0 - miss / self.distance, 0.0, 1.0), 0.0)
            heading = obs[:, S.HEADING]
            side = offset / np.maximum(miss, 1e-9)[..., None]
            side_xy = to_heading_frame(side[..., :2], np.cos(heading)[:, None], np.sin(heading)[:, None])
            out[:, :K, 0] = threat
            out[:, :K, 1] = threat * (1.0 - t / self.horizon)
            out[:, :K, 2:4] = threat[..., None] * side_xy
            out[:, :K, 4] = threat * side[..., 2]
        return out.reshape(n, self.size)
