"""dynamic_apf: seed 001's improved APF for moving targets and moving obstacles.

Seed 001's equations are badly damaged in its text; each term below is its description,
reconstructed from the standard source it builds on (docs/controllers/dynamic_apf.md lists every
reconstruction):

1. **Attraction to a moving target** (seed 001 §3.1, after Ge & Cui 2002, "Dynamic motion planning
   for mobile robots using potential field method"): F_att = k_att (p_g − p) + k_vel (v_g − v), the
   position part capped at ``attraction_range`` ("a maximum gravitational distance").
2. **Repulsion that vanishes at the goal** (§3.1, "when the UAV approaches the target point, the
   repulsion gradually becomes zero"): the goal-distance-weighted repulsion of Ge & Cui 2000
   (``forces.goal_weighted_repulsion``, n = ``goal_exponent``) with the weight (ρ_g/ρ0)ⁿ capped at
   1 (ours: full repulsion farther than ρ0 from the goal), from each obstacle's closest point —
   for a cylinder, the smallest ellipsoid enclosing it (eq. 14).
3. **Relative-velocity repulsion** (eq. 7): while the UAV closes on an obstacle
   (θ ∈ (−π/2, π/2) between the relative velocity and the line to it) within ρ0, a force
   k_rv (v_close / v_max)(1/ρ − 1/ρ0) perpendicular to that line, on the side the relative
   velocity already passes ("the relative speed repulsion force is perpendicular to the relative
   position").
4. **Direction coordination** (eqs 21–23, the collinear case): when repulsion and attraction are
   nearly opposite, a force across them — seed 000's regulating force (``forces.regulating_force``).
5. **Rotating vector field** (eqs 15–17): within ρ0 of an obstacle, a tangential field in the
   horizontal plane, clockwise or counter-clockwise — the sense that turns toward the goal side.

Neighbors repel like obstacles (relative velocity included) from their dead-reckoned positions.

6. **Consensus formation** (seed 001 §4, eqs 8–13, after the consensus protocol its ref. [7] builds
   on; the option ``consensus_formation``, active when the scenario has a ``formation``): every UAV
   broadcasts its agent index (message slot 0 = (index + 1)/N, inside the message range [−1, 1]); a follower i adds
   ε Σ_j (x_j − x_i − r_ij) over the neighbors j it hears (a_ij = 1; eq. 13, in units of
   ``length_scale``, each gap capped at ``attraction_range``), r_ij its slot offset from j's in the
   formation's frame, to β·R_i, its own APF force (β = 1).  The leader adds the same sum with gain
   α (eq. 12's Σ α r term, read as the leader's pull toward the formation: it waits for
   followers that lag).  In formation the UAVs repel each other only within
   ``formation_min_distance`` (seed 001 §5 step 5's d_min) instead of ρ1.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from apf_marl.controllers import forces
from apf_marl.controllers.base import Controller
from apf_marl.controllers.formation import FormationRoles
from apf_marl.controllers.params import ApfParams
from apf_marl.controllers.perception import Perception

__all__ = ["DynamicApf", "DynamicApfParams", "ellipsoid_clearance"]


@dataclass(frozen=True)
class DynamicApfParams(ApfParams):
    """configs/apf_seed000.yaml ``dynamic_apf`` (seed 001 gives no values: all ours)."""

    velocity_gain: float
    attraction_range: float
    goal_exponent: float
    relative_velocity_gain: float
    rotation_gain: float
    regulating_epsilon: float
    ellipsoid: float = 1.0
    floor_never_pushes_down: float = 1.0
    consensus_formation: float = 1.0
    formation_gain: float = 1.0
    formation_min_distance: float = 30.0
    leader_formation_gain: float = 0.0
    formation_leader_speed: float = 1.0


def ellipsoid_clearance(rel: np.ndarray, radius: np.ndarray, half_height: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Clearance from the UAV to the smallest ellipsoid enclosing each cylinder, and the unit
    vector from the ellipsoid toward the UAV (seed 001 eq. 14, reconstructed).

    ``rel (..., 3)``: UAV − cylinder centre.  The minimum-volume ellipsoid around a cylinder of
    radius r and half-height c has semi-axes √(3/2)·r (horizontal) and √3·c (vertical) — eq. 14
    prints 3r² and 3h² under the squares, with its axes garbled.  The clearance is measured along
    the ray from the centre: (‖D⁻¹ rel‖ − 1) · ‖rel‖ / ‖D⁻¹ rel‖, the gradient direction D⁻² rel.
    """
    axes = np.stack([math.sqrt(1.5) * radius, math.sqrt(1.5) * radius, math.sqrt(3.0) * half_height], axis=-1)
    scaled = rel / np.maximum(axes, 1e-9)
    s = np.sqrt((scaled * scaled).sum(axis=-1))
    length = np.sqrt((rel * rel).sum(axis=-1))
    clearance = (s - 1.0) * length / np.maximum(s, 1e-12)
    grad = rel / np.maximum(axes, 1e-9) ** 2
    away, _ = forces.unit(grad)
    return clearance, away


class DynamicApf(Controller):
    """Seed 001's dynamic APF (module doc), flown by the shared command law."""

    name = "dynamic_apf"
    Params = DynamicApfParams

    def __init__(self, env=None, **kwargs) -> None:
        super().__init__(env, **kwargs)
        f = self.scenario.formation
        self.formation = f if (self.params.consensus_formation and f is not None
                               and self.layout.message_size >= 1) else None
        if self.formation is not None:
            self.roles = FormationRoles(self.scenario, f)
            self.offsets = self.roles.offsets

    def _obstacles(self, p: Perception) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per agent and slot: clearance, unit vector toward the UAV, the obstacle's velocity and
        its centre relative to the UAV (``(N, M)``, ``(N, M, 3)`` ×3)."""
        g = p.obstacles
        clearance, closest = g.closest()
        away, _ = forces.unit(-closest)
        if not g.any:
            z = np.zeros(clearance.shape + (3,))
            return clearance, away, z, z
        if self.params.ellipsoid:
            cyl = g.is_cyl
            c_el, a_el = ellipsoid_clearance(-g.center, g.cyl_radius, g.half_height)
            # a cylinder standing on the floor (terrain) never pushes down, toward the ground (ours)
            floor = float(self.scenario.bounds.min[2])
            grounded = (p.position[:, None, 2] + g.center[..., 2] - g.half_height) <= floor + self.params.safe_distance
            if self.params.floor_never_pushes_down:
                a_el[..., 2] = np.where(grounded, np.maximum(a_el[..., 2], 0.0), a_el[..., 2])
                a_el, _ = forces.unit(a_el)
            clearance = np.where(cyl, c_el, clearance)
            away = np.where(cyl[..., None], a_el, away)
        return clearance, away, g.velocity, g.center

    def forces(self, p: Perception, me: np.ndarray | None = None) -> np.ndarray:
        """The total force per agent; ``me`` the agents' indices in the scenario (the formation's
        roles; None: no formation)."""
        c = self.params
        in_formation = self.formation is not None and me is not None
        scale = c.length_scale
        goal_velocity = p.goal_velocity
        to_goal = p.goal
        dist = np.maximum(p.goal_distance, 1e-9)
        capped = to_goal * (np.minimum(dist, c.attraction_range) / dist)[:, None]
        f_att = forces.attraction(capped, c.k_att, scale) + c.velocity_gain * (goal_velocity - p.velocity) / scale
        u_goal = to_goal / dist[:, None]
        # the goal weighting (ρ_g/ρ0)ⁿ capped at 1 (ours): full repulsion beyond ρ0 of the goal,
        # fading to 0 at it — ρ_g enters Ge & Cui's formula as min(ρ_g, ρ0)·(scale/ρ0)
        weight_distance = (np.minimum(dist, c.influence_obstacle) * (scale / c.influence_obstacle))[:, None]
        clearance, away, ob_velocity, ob_center = self._obstacles(p)
        f1, f2 = forces.goal_weighted_repulsion(away, clearance, u_goal[:, None], weight_distance, c.k_rep,
                                                c.influence_obstacle, c.goal_exponent, scale)
        f_rep1 = f1.sum(axis=1)
        f_rep = f_rep1 + f2.sum(axis=1)
        f_rep = f_rep + self._relative_velocity(p.velocity, ob_velocity, away, clearance, c.influence_obstacle)
        f_rep = f_rep + self._rotation(ob_center, clearance, to_goal, c.influence_obstacle)
        if p.nb_position.shape[1]:  # neighbors as moving obstacles (ours)
            away_nb, dist_nb = forces.unit(-p.nb_position)
            dist_nb = np.where(p.nb_valid, dist_nb, np.inf)
            influence_uav = c.formation_min_distance if in_formation else c.influence_uav
            g1, g2 = forces.goal_weighted_repulsion(away_nb, dist_nb, u_goal[:, None], weight_distance, c.k_rep,
                                                    influence_uav, c.goal_exponent, scale)
            f_rep1 = f_rep1 + g1.sum(axis=1)
            f_rep = f_rep + g1.sum(axis=1) + g2.sum(axis=1)
            f_rep = f_rep + self._relative_velocity(p.velocity, p.nb_velocity, away_nb, dist_nb, influence_uav)
        side = np.ones(p.position.shape[0])
        consensus = 0.0
        if in_formation:
            # a follower that hears the leader flies the leader's velocity (as a force: v_L/v_max·F_sat,
            # ours, the consensus protocol's reference velocity) plus the consensus term, not toward its goal
            consensus, v_lead, follows = self._consensus(p, me)
            feed_forward = v_lead * (c.force_saturation / float(self.high[0]))
            f_att = np.where(follows[:, None], feed_forward, f_att)
        f_coord = forces.regulating_force(f_rep1, f_att, c.regulating_epsilon, side)
        total = f_att + f_rep + f_coord + consensus
        if in_formation:
            # the leader flies at most this fraction of v_max, so that followers can catch up (ours)
            cap = c.formation_leader_speed * c.force_saturation
            size = np.sqrt((total * total).sum(axis=-1))
            lead = (me == self.formation.leader) & (size > cap)
            total = np.where(lead[:, None], total * (cap / np.maximum(size, 1e-12))[:, None], total)
        return total

    def _consensus(self, p: Perception, me: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Seed 001 eq. 13's consensus term ε Σ_j (x_j − x_i − r_ij) of each follower (α instead of
        ε for the leader, eq. 12), from the neighbors' broadcast indices; ``(N, 3)``; with the
        leader's velocity ``(N, 3)`` and whether each agent hears it ``(N,)``."""
        c, f = self.params, self.formation
        n = len(self.offsets)
        if not p.nb_position.shape[1]:
            z = np.zeros((len(me), 3))
            return z, z, np.zeros(len(me), dtype=bool)
        ids = np.rint(p.nb_message[..., 0] * n).astype(np.int64) - 1
        heard = p.nb_valid & (ids >= 0) & (ids < n)
        ids = np.where(heard, ids, 0)
        is_leader = heard & (ids == f.leader)
        hears_leader = is_leader.any(axis=1)
        v_l = p.nb_velocity[np.arange(len(me)), np.argmax(is_leader, axis=1)]
        v_l = np.where(hears_leader[:, None], v_l, 0.0)
        if f.frame == "leader":  # the V turns with the leader's ground track (own track without it in sight)
            own = np.arctan2(p.velocity[:, 1], p.velocity[:, 0])
            psi = np.where(hears_leader, np.arctan2(v_l[:, 1], v_l[:, 0]), own)
        else:
            psi = np.zeros(len(me))
        r = self.offsets[ids] - self.offsets[me][:, None, :]  # r_ij in the formation's frame
        r_world = FormationRoles.turned(r, psi[:, None])
        gap = np.where(heard[..., None], p.nb_position - r_world, 0.0)
        size = np.sqrt((gap * gap).sum(axis=-1, keepdims=True))
        gap = gap * (np.minimum(size, c.attraction_range) / np.maximum(size, 1e-9))
        follower = me != f.leader
        gain = np.where(follower, c.formation_gain, c.leader_formation_gain)[:, None]
        return gain * gap.sum(axis=1) / c.length_scale, v_l, follower & hears_leader

    def _relative_velocity(self, velocity: np.ndarray, other_velocity: np.ndarray, away: np.ndarray,
                           distance: np.ndarray, influence: float) -> np.ndarray:
        """Seed 001 eq. 7 (reconstructed): k_rv · (v_close / v_max) · (1/ρ − 1/ρ0), distances in
        units of ``length_scale``, perpendicular to the line to the obstacle on the side the
        relative velocity passes it; zero while the UAV does not close on it."""
        c = self.params
        rel_v = velocity[:, None, :] - other_velocity  # (N, M, 3) UAV relative to the obstacle
        toward = -away  # UAV → obstacle
        closing = (rel_v * toward).sum(axis=-1)
        lateral = rel_v - closing[..., None] * toward
        lat_unit, lat_norm = forces.unit(lateral)
        # head-on: no lateral part, pass on the left of the line (horizontal normal)
        left = np.stack([-toward[..., 1], toward[..., 0], np.zeros_like(toward[..., 0])], axis=-1)
        left, _ = forces.unit(left)
        direction = np.where((lat_norm > 1e-6)[..., None], lat_unit, left)
        rho = np.maximum(distance, 1e-3)
        v_ref = float(self.high[0])
        gain = np.where((closing > 0) & (distance < influence),
                        c.relative_velocity_gain * (closing / v_ref) * c.length_scale * (1.0 / rho - 1.0 / influence),
                        0.0)
        return (gain[..., None] * direction).sum(axis=1)

    def _rotation(self, center: np.ndarray, clearance: np.ndarray, to_goal: np.ndarray, influence: float) -> np.ndarray:
        """Seed 001 eqs 16–17 (reconstructed): a horizontal tangential field round each obstacle
        within ρ0, k_rot (1/ρ − 1/ρ0) (distances in units of ``length_scale``), its sense
        (clockwise or counter-clockwise) the one that turns toward the goal."""
        c = self.params
        radial = -center  # obstacle → UAV
        tangent_ccw = np.stack([-radial[..., 1], radial[..., 0], np.zeros_like(radial[..., 0])], axis=-1)
        tangent_ccw, _ = forces.unit(tangent_ccw)
        sense = np.where((tangent_ccw * to_goal[:, None, :]).sum(axis=-1) >= 0.0, 1.0, -1.0)
        rho = np.maximum(clearance, 1e-3)
        gain = np.where(clearance < influence, c.rotation_gain * c.length_scale * (1.0 / rho - 1.0 / influence), 0.0)
        return ((gain * sense)[..., None] * tangent_ccw).sum(axis=1)

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        c = self.params
        p = Perception.from_batch(observations, self.layout, compensate=True)
        turn = np.array([self.memory.get(a, {}).get("turn", 0.0) if c.turn_memory else 0.0 for a in agents])
        out = np.zeros((observations.shape[0], self.action_size), dtype=np.float32)
        me = None
        if self.formation is not None:
            me = self.roles.indices(agents)
            out[:, 3] = (me + 1) / len(self.offsets)  # the broadcast formation index
        out[:, :3] = forces.force_to_action(
            self.forces(p, me), p.heading, p.gamma, self.low, self.high, self.gamma_bounds, self.response_time,
            c.force_saturation, turn, p.speed, self.speed_gain,
        )
        for a, side in zip(agents, turn.tolist()):
            self.memory.setdefault(a, {})["turn"] = side
        return out
