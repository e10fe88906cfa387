"""IM-APF: collision-risk judgment, evaluated virtual sub-targets and an adaptive step (seed 003 §3).

The paper plans in the plane with circular obstacles.  Per agent and step:

1. **Obstacle model** (eq. 7): every sensed obstacle (and every received neighbor) is a circle in
   the horizontal plane — a cylinder its own, a box or U-shape its circumscribed circle — grown by
   the safety distance: d_safe = r + L_safe (the paper's d_o + d_u, the benchmark's L_safe ≥ the
   UAV radius playing the UAV's part).  Obstacles that do not reach the UAV's altitude band are
   left out: IM-APF never climbs to avoid.
2. **Collision risk** (eq. 8): obstacles within the detection distance d_pre and the sector β
   ahead are at risk when the flight direction ψ (the ground track) lies between the boundary
   angles θ_R, θ_L of their safety circle.
3. **Virtual sub-target** (eqs 9–10): for the nearest obstacle at risk (Situation 1), or the
   nearest obstacle when the UAV is stuck (Situation 2), the two points at d_safe from its centre
   on the perpendicular L2 to the UAV–obstacle line L1.
4. **Evaluation** (eqs 11–12): J_i = Σ_j (e^(−ω_j))², ω_j = ρ(P_obs_j, L_dum_i) − (ρ_eff + α),
   over the obstacles beyond L2 within 4 ρ_eff of the line L_dum_i from candidate i to the goal;
   the smaller J wins.
5. **Attraction** (eqs 13–16): F = k_att e^λ û_goal (+ k_att e^((γ/ρ_dum)ⁿ) û_dum while a
   sub-target exists), λ = ρ(P_s, P_goal) / (ρ(P_cur, P_goal) + ρ(P_s, P_goal)/2).  No repulsion.
6. **Adaptive step** (eqs 17–18): L from the heading ψ, the obstacle boundary angle θ, the
   obstacle bearing θ_T and the sub-target bearing δ, clipped to [0.8 S_t, 1.8 S_t]; flown as the
   speed v = v_max · L_z / (1.8 S_t), so the longest step is v_max · dt.

Garbled formulas, deviations and what is ours are listed in docs/controllers/im_apf.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from apf_marl.controllers import forces
from apf_marl.controllers.base import Controller
from apf_marl.controllers.params import ApfParams
from apf_marl.controllers.perception import Perception
from apf_marl.world.angles import wrap_angle

__all__ = ["ImApf", "ImApfParams", "adaptive_step", "evaluation_factor", "sub_target_candidates"]


@dataclass(frozen=True)
class ImApfParams(ApfParams):
    """configs/apf_seed000.yaml ``im_apf`` (seed 003 Table 2 where its values survived)."""

    detection_distance: float
    detection_angle_deg: float
    sub_target_gain: float
    sub_target_exponent: float
    goal_exponent: float
    evaluation_constant: float
    step_min: float
    step_max: float
    sub_target_reach: float
    stall_window: float
    stall_distance: float
    prediction_horizon: float
    tangent_sub_target: float = 1.0
    clear_way_check: float = 1.0
    first_on_the_way: float = 1.0
    goal_circle_shrink: float = 1.0
    sub_target_gain_scaled: float = 1.0
    waypoint_bounds_check: float = 1.0


def sub_target_candidates(center: np.ndarray, d_safe: float, tangent: bool = False) -> np.ndarray:
    """The two points at ``d_safe`` from the obstacle centre on the perpendicular L2 to the
    UAV–obstacle line L1 (seed 003 eqs 9–10), UAV at the origin: ``(2, 2)``, the left one first.

    Eqs 9–10 write the points as x_obs ± √(d²/(1 + k²)), y_obs ± k √(d²/(1 + k²)), with k the
    slope of L2 (the text calls it L1's; along L1 the points would lie in front of and behind the
    obstacle, not beside it).  The unit normal form used here is the same points without the
    infinite slope of a vertical L2.

    With ``tangent`` (ours, ``tangent_sub_target``) the way to the sub-target never cuts into the
    safety circle: from D ≥ 1.2 d_safe (D the distance to the centre) the points move out along L2
    to d_safe · D / √(D² − d_safe²), where the straight way from the UAV touches the circle
    (eqs 9–10's way cuts in by up to d_safe (1 − D/√(D² + d_safe²)), and a U-shape's corner lies
    on its circumscribed circle); nearer, they are the points 45° round from the UAV (seen
    from the centre) at max(1.2 d_safe, 1.7 D) from it, so the way to them leads round and
    outward (10° out from the tangent): a UAV the heading loop carried close, or inside, is led out.
    """
    dist = max(float(np.hypot(*center)), 1e-12)
    u = center / dist
    normal = np.array([-u[1], u[0]])
    if not tangent:
        return np.stack([center + d_safe * normal, center - d_safe * normal])
    if dist >= 1.2 * d_safe:
        offset = d_safe * dist / math.sqrt(dist**2 - d_safe**2)
        return np.stack([center + offset * normal, center - offset * normal])
    a = math.pi / 4  # 45° round the centre from the UAV, far enough out that the way leads outward
    r = max(1.2 * d_safe, 1.2 * dist / math.cos(a))
    back = -u
    left = center + r * (math.cos(a) * back + math.sin(a) * normal)
    right = center + r * (math.cos(a) * back - math.sin(a) * normal)
    return np.stack([left, right])


def _segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points ``(M, 2)`` to the segment a–b."""
    ab = b - a
    t = np.clip((points - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    return np.hypot(*(points - (a + t[:, None] * ab)).T)


def evaluation_factor(candidate: np.ndarray, goal: np.ndarray, centers: np.ndarray, radii: np.ndarray,
                      influence: float, alpha: float, scale: float) -> float:
    """J = Σ_j (e^(−ω_j))², ω_j = ρ(P_obs_j, L_dum) − (ρ_eff + α), over the obstacles j with
    ρ(P_obs_j, L_dum) < 4 ρ_eff (seed 003 eqs 11–12; eq. 12's sums are garbled in the text and
    read here as one sum over those obstacles).

    ρ is the distance from obstacle j's safety circle (``centers``, ``radii``) to the segment from
    the candidate to the goal (ours: the paper measures from the obstacle's position; its circles
    are of one size), in units of ``scale`` as every force of the project.  ρ_eff + α is common to
    both candidates and so cannot change which one wins; it is kept for the formula's sake.
    """
    if not len(centers):
        return 0.0
    rho = np.maximum(_segment_distance(centers, candidate, goal) - radii, 0.0)
    near = rho < 4.0 * influence
    omega = (rho[near] - (influence + alpha)) / scale
    return float(np.sum(np.exp(-2.0 * omega)))


def _first_on_the_way(direction: float, centers: np.ndarray, d_safe: np.ndarray, clearance: np.ndarray,
                      risk: np.ndarray) -> int:
    """The obstacle at risk whose safety circle the way along ``direction`` enters first (ours:
    the text's "obstacle ahead"); among circles the UAV is inside, the nearest by true clearance."""
    _, _, entry = forces.ray_circle_entry(centers, d_safe, np.array([math.cos(direction), math.sin(direction)]))
    key = np.where(risk, entry + 1e-6 * np.maximum(clearance, 0.0), np.inf)
    return int(np.argmin(key))


def adaptive_step(psi: float, theta: float, theta_t: float, delta: float) -> float:
    """L / S_t of seed 003 eq. 17 on the sub-target's side (angles relative to it, radians).

    (a) θ < ψ < δ: L = S_t ln(2e + ((ψ − θ)/(δ − θ) − 1)²) — heading between the obstacle's
        boundary and the sub-target (escape angle δ − θ);
    (b) θ_T < ψ < θ: L = S_t ln(e − (θ − ψ)/(θ − θ_T)) — heading between the obstacle's centre
        line and its boundary (collision angle θ − θ_T).
    Elsewhere (ours; eq. 17 leaves it open): 1.8 (the longest step, as with no risk) beyond δ,
    and 0.8 (the shortest) when heading across the centre line.  Angles are measured so that
    the sub-target's side is positive: θ_T ≤ θ; eq. 18's clip to [0.8, 1.8] is the caller's.
    """
    if psi >= delta and psi >= theta:
        return 1.8
    if theta < psi < delta:
        return math.log(2 * math.e + ((psi - theta) / (delta - theta) - 1.0) ** 2)
    if theta_t < psi <= theta:
        return math.log(math.e - (theta - psi) / max(theta - theta_t, 1e-12))
    return 0.8


class ImApf(Controller):
    """IM-APF of seed 003 (module doc), flown at the goal's altitude by the shared command law."""

    name = "im_apf"
    Params = ImApfParams

    # -- geometry -------------------------------------------------------------------------------
    def _circles(self, p: Perception, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Agent ``i``'s obstacles and neighbors as horizontal circles: centres ``(M, 2)``
        relative to it, physical radii, safety radii d_safe and true clearances ``(M,)``."""
        c = self.params
        g = p.obstacles
        centers, radius, clearance = np.zeros((0, 2)), np.zeros(0), np.zeros(0)
        if g.any:
            valid = g.valid[i]
            reach = np.abs(g.center[i, :, 2]) <= g.half_height[i] + c.safe_distance  # spans our altitude
            keep = valid & reach
            centers = g.center[i, keep, :2]
            radius = g.horizontal_radius()[i, keep]
            clearance = g.closest()[0][i, keep]
        if p.nb_position.shape[1]:  # ours (seed 003 has one UAV): a neighbor where it will be at closest approach
            nb = p.nb_valid[i]
            r = p.nb_position[i, nb, :2]
            w = p.nb_velocity[i, nb, :2] - p.velocity[i, :2]
            t_cpa = np.clip(-(r * w).sum(axis=1) / np.maximum((w * w).sum(axis=1), 1e-12), 0.0, c.prediction_horizon)
            centers = np.concatenate([centers, r + p.nb_velocity[i, nb, :2] * t_cpa[:, None]])
            radius = np.concatenate([radius, np.full(int(nb.sum()), self.scenario.uav.radius + c.safe_distance)])
            clearance = np.concatenate([clearance, np.hypot(r[:, 0], r[:, 1]) - self.scenario.uav.radius])
        d_safe = radius + c.safe_distance
        # ours: a safety circle round the goal would keep the UAV from it for ever (a box's
        # circumscribed circle reaches far past its faces): it shrinks to pass through the goal
        goal_gap = np.hypot(*(centers - p.goal[i, :2]).T) if len(centers) else np.zeros(0)
        if c.goal_circle_shrink:
            d_safe = np.minimum(d_safe, np.maximum(goal_gap, 1e-6))
        return centers, radius, d_safe, clearance

    def _at_risk(self, direction: float, centers: np.ndarray, d_safe: np.ndarray, goal_distance: float,
                 sector: bool) -> np.ndarray:
        """Eq. 8: whether flying along ``direction`` enters each safety circle, for the circles
        within d_pre (and, with ``sector``, within β/2 of the direction) that lie nearer than the
        goal (ours: an obstacle beyond the goal is not in the way)."""
        c = self.params
        dist = np.hypot(centers[:, 0], centers[:, 1])
        bearing = np.arctan2(centers[:, 1], centers[:, 0])
        off = np.abs(wrap_angle(bearing - direction))
        inside = dist <= d_safe
        half = np.arcsin(np.clip(d_safe / np.maximum(dist, 1e-12), 0.0, 1.0))
        risk = np.where(inside, off < np.pi / 2, off <= half)
        near = (dist - d_safe <= c.detection_distance) & (dist - d_safe < goal_distance)
        if sector:
            near &= inside | (off <= np.deg2rad(c.detection_angle_deg) / 2 + half)
        return risk & near

    def _choose(self, p: Perception, i: int, k: int, centers: np.ndarray, d_safe: np.ndarray,
                direction: float, exclude_side: float = 0.0) -> tuple[np.ndarray, float]:
        """The sub-target (relative, 2D) for obstacle ``k`` by the evaluation factor J (eqs 9–12)
        and its side (+1 left of the UAV–obstacle line, −1 right)."""
        c = self.params
        cand = sub_target_candidates(centers[k], float(d_safe[k]), tangent=bool(c.tangent_sub_target))
        goal = p.goal[i, :2]
        axis = centers[k] / max(float(np.hypot(*centers[k])), 1e-12)
        beyond = centers @ axis + d_safe >= float(centers[k] @ axis)  # obstacles reaching past L2
        sides = np.sign(axis[0] * cand[:, 1] - axis[1] * cand[:, 0])
        scores = []
        for j in range(2):
            J = evaluation_factor(cand[j], goal, centers[beyond], d_safe[beyond], c.influence_obstacle,
                                  c.evaluation_constant, c.length_scale)
            turn = abs(float(wrap_angle(math.atan2(cand[j, 1], cand[j, 0]) - direction)))
            ok = True
            if c.waypoint_bounds_check:
                ok = bool(self._inside_field(p.position[i, :2] + cand[j]))
            blocked = False
            if c.clear_way_check:  # §3.4's premise, checked (ours): no other safety circle on the way
                others = np.arange(len(centers)) != k
                others &= np.hypot(centers[:, 0], centers[:, 1]) > d_safe  # not one the UAV is inside
                blocked = bool((_segment_distance(centers[others], np.zeros(2), cand[j]) < d_safe[others]).any())
            scores.append((not ok, blocked, sides[j] == exclude_side, J, turn))
        pick = min(range(2), key=lambda j: scores[j])
        return cand[pick], float(sides[pick])

    def _inside_field(self, point: np.ndarray) -> bool:
        """Whether an absolute horizontal point lies at least L_safe inside the field (generic,
        ``waypoint_bounds_check``)."""
        lo = np.asarray(self.scenario.bounds.min[:2], float) + self.params.safe_distance
        hi = np.asarray(self.scenario.bounds.max[:2], float) - self.params.safe_distance
        return bool(np.all(point >= lo) and np.all(point <= hi))

    # -- one agent ------------------------------------------------------------------------------
    def _plan(self, p: Perception, i: int, mem: dict) -> tuple[np.ndarray, float]:
        """Agent ``i``'s force direction (3D) and step L_z / S_t."""
        c = self.params
        pos = p.position[i]
        if "start" not in mem:
            mem.update(start=pos.copy(), sub=None, side=0.0, history=[])
        hist = mem["history"]
        hist.append(pos[:2].copy())
        window = max(2, int(round(c.stall_window / self.dt)))
        del hist[:-window]
        v = p.velocity[i, :2]
        direction = math.atan2(v[1], v[0]) if float(v @ v) > 1e-6 else float(p.heading[i])
        goal_rel = p.goal[i]
        goal_distance = float(np.hypot(goal_rel[0], goal_rel[1]))
        centers, radius, d_safe, clearance = self._circles(p, i)
        goal_bearing = math.atan2(goal_rel[1], goal_rel[0])
        risk = self._at_risk(direction, centers, d_safe, goal_distance, sector=True)
        sub = mem["sub"]
        if sub is not None:
            sub_rel = sub - pos[:2]
            clear = not self._at_risk(goal_bearing, centers, d_safe, goal_distance, sector=False).any()
            outside = float(np.hypot(*(mem["obstacle"] - pos[:2]))) >= mem["d_safe"]
            if (outside and float(np.hypot(*sub_rel)) <= c.sub_target_reach) or clear:
                mem["sub"] = sub = None  # reached, or the straight way to the goal is open
        moved = float(np.hypot(*(hist[-1] - hist[0]))) if len(hist) == window else np.inf
        stuck = moved < c.stall_distance and len(centers) > 0
        if stuck:  # Situation 2: a local minimum; a sub-target on the nearest obstacle, other side
            k = int(np.argmin(clearance))
            target, side = self._choose(p, i, k, centers, d_safe, direction, exclude_side=mem["side"])
            mem.update(sub=pos[:2] + target, side=side, obstacle=pos[:2] + centers[k],
                       radius=float(radius[k]), d_safe=float(d_safe[k]), history=hist[-1:])
            sub = mem["sub"]
        elif risk.any():  # Situation 1: collision risk ahead
            if c.first_on_the_way:
                k = _first_on_the_way(direction, centers, d_safe, clearance, risk)
            else:  # the nearest obstacle at risk, by clearance
                k = int(np.argmin(np.where(risk, clearance, np.inf)))
            same = sub is not None and float(np.hypot(*(pos[:2] + centers[k] - mem["obstacle"]))) <= radius[k]
            if same:  # still at risk from the obstacle being avoided: its sub-target anew from here, same side
                cand = sub_target_candidates(centers[k], float(d_safe[k]), tangent=bool(c.tangent_sub_target))
                axis = centers[k] / max(float(np.hypot(*centers[k])), 1e-12)
                side = mem["side"]
                target = cand[0] if np.sign(axis[0] * cand[0, 1] - axis[1] * cand[0, 0]) == side else cand[1]
            else:
                target, side = self._choose(p, i, k, centers, d_safe, direction)
            mem.update(sub=pos[:2] + target, side=side, obstacle=pos[:2] + centers[k], radius=float(radius[k]),
                       d_safe=float(d_safe[k]))
            sub = mem["sub"]
        # eqs 13-16: improved attraction, plus the sub-target's while it exists
        rho_s = float(np.linalg.norm(p.goal[i] + pos - mem["start"]))
        rho_s = max(rho_s, 1e-9)
        lam = rho_s**c.goal_exponent / (float(p.goal_distance[i]) + rho_s / 2) / c.length_scale ** (c.goal_exponent - 1)
        u_goal, _ = forces.unit(goal_rel[None])
        force = c.k_att * math.exp(min(lam, 50.0)) * u_goal[0]
        step = c.step_max
        if sub is not None:
            sub_rel = sub - pos[:2]
            rho_d = max(float(np.hypot(*sub_rel)), 1e-9)
            # eq. 15's distance parameter (ours): sub_target_gain · d_safe, at least 2 d_pre, so
            # that the sub-target outweighs the goal (e^λ ≤ e²) from where it is set
            gamma = 2.0 * c.detection_distance
            if c.sub_target_gain_scaled:
                gamma = max(c.sub_target_gain * mem["d_safe"], gamma)
            gain = math.exp(min((gamma / rho_d) ** c.sub_target_exponent, 50.0))  # e^50: dominant, and finite × k_att
            force = force + c.k_att * gain * np.array([sub_rel[0], sub_rel[1], 0.0]) / rho_d
            obstacle_rel = mem["obstacle"] - pos[:2]
            theta_t = math.atan2(obstacle_rel[1], obstacle_rel[0])
            side = mem["side"]
            dist = max(float(np.hypot(*obstacle_rel)), 1e-9)
            theta = math.asin(min(1.0, mem["radius"] / dist))
            delta = side * float(wrap_angle(math.atan2(sub_rel[1], sub_rel[0]) - theta_t))
            psi = side * float(wrap_angle(direction - theta_t))
            step = adaptive_step(psi, theta, 0.0, delta)
        elif risk.any():
            step = c.step_min
        return force, float(np.clip(step, c.step_min, c.step_max))

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        c = self.params
        p = Perception.from_batch(observations, self.layout, compensate=True)
        n = observations.shape[0]
        force = np.zeros((n, 3))
        for i, a in enumerate(agents):
            mem = self.memory.setdefault(a, {})
            f, step = self._plan(p, i, mem)
            u, _ = forces.unit(f[None])
            force[i] = u[0] * c.force_saturation * step / c.step_max  # ‖F‖ sets v = v_max · L_z / l_max
        turn = np.array([self.memory[a].get("turn", 0.0) if c.turn_memory else 0.0 for a in agents])
        out = np.zeros((n, self.action_size), dtype=np.float32)
        out[:, :3] = forces.force_to_action(
            force, p.heading, p.gamma, self.low, self.high, self.gamma_bounds, self.response_time,
            c.force_saturation, turn, p.speed, self.speed_gain,
        )
        for a, side in zip(agents, turn.tolist()):
            self.memory[a]["turn"] = side
        return out
