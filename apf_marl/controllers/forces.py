"""APF building blocks shared by every variant (no variant re-implements a force).

All functions are vectorised over a leading agent axis and, where it applies, a slot axis
(neighbors K or obstacles M).  Normalisation used by every force here: distances are divided
by one length scale (``scale``; configs: ``length_scale`` = 100 m, seed 000's threshold d¹), so
the gains of seed 000 §3 (k_att = 1, k_rep = 40) act on dimensionless distances.  Forces are then
dimensionless too; only their direction and their size relative to each other matter.
"""

from __future__ import annotations

import numpy as np

from apf_marl import _libm
from apf_marl.controllers import compiled_forces as compiled

__all__ = [
    "attraction",
    "conflict_coefficient",
    "force_to_action",
    "goal_weighted_repulsion",
    "khatib_repulsion",
    "obstacle_conflicts",
    "ray_circle_entry",
    "regulating_force",
    "unit",
    "uav_conflicts",
    "scan_points",
    "virtual_target_scan",
]

_NO_TURN = np.zeros(0)  # the kernel's turn_side when the caller keeps none


def unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors along the last axis and the norms (zero vectors stay zero: v / max(‖v‖, 1e-12))."""
    u, n = compiled.unit_rows(np.ascontiguousarray(v, dtype=float).reshape(-1, 3))
    return u.reshape(v.shape), n.reshape(v.shape[:-1])


def attraction(goal_vector: np.ndarray, k_att: float, scale: float) -> np.ndarray:
    """F_att = k_att (ξ_goal − ξ) (seed 000 §2.3.1; Khatib 1986; seed 002 eq. 4), in units of ``scale``."""
    return k_att * goal_vector / scale


def khatib_repulsion(
    away: np.ndarray, distance: np.ndarray, k_rep: np.ndarray | float, influence: float, scale: float
) -> np.ndarray:
    """F_rep = k_rep (1/ρ − 1/ρ0) (1/ρ²) ∇ρ for ρ ≤ ρ0, else 0 (Khatib 1986; seed 002 eq. 6).

    ``away (..., 3)`` is the unit vector from the obstacle's closest point to the UAV (∇ρ) and
    ``distance (...)`` the clearance ρ.  Distances in units of ``scale``; ρ is floored at 1 mm.
    """
    rho = np.maximum(distance, 1e-3) / scale
    rho0 = influence / scale
    mag = np.where(distance <= influence, k_rep * (1.0 / rho - 1.0 / rho0) / rho**2, 0.0)
    return mag[..., None] * away


def goal_weighted_repulsion(
    away: np.ndarray,
    distance: np.ndarray,
    to_goal: np.ndarray,
    goal_distance: np.ndarray,
    eta: np.ndarray | float,
    influence: float,
    n: float,
    scale: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Ge & Cui (2000) repulsion U = ½ η (1/ρ − 1/ρ0)² ρ_gⁿ, split into its two components.

    −∇U = F1 n_OR + F2 n_RG with F1 = η (1/ρ − 1/ρ0) ρ_gⁿ / ρ² (away from the obstacle) and
    F2 = (n/2) η (1/ρ − 1/ρ0)² ρ_g^(n−1) (toward the goal) — seed 000 §2.3.2, F¹_obs and F²_obs.
    ``to_goal (..., 3)`` is the unit vector UAV → goal.  Returns ``(F1 vectors, F2 vectors)``.
    Distances in units of ``scale``; ρ is floored at 1 mm, and both are 0 beyond ρ0.
    """
    rho_g = goal_distance / scale
    eta = eta if np.shape(eta) == distance.shape else np.broadcast_to(eta, distance.shape)
    power_n, power_n1 = _libm.power(rho_g, n), _libm.power(rho_g, n - 1.0)
    return compiled.goal_weighted_repulsion(away, distance, to_goal, power_n, power_n1, eta, influence, n, scale)


def ray_circle_entry(centers: np.ndarray, radii: np.ndarray, direction: np.ndarray,
                     length: np.ndarray | float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Where a ray from the origin along ``direction / length`` (a unit vector: ``(2,)``, or one
    per circle ``(M, 2)``; ``length`` its norm) enters circles of ``radii (M,)`` centred at
    ``centers (M, 2)``: ``(along, across², entry)`` — the centre's distance along the ray and its
    squared distance across it, and the distance to the entry point max(along − √(r² − across²), 0)
    (0 inside a circle; it means something only where the ray meets the circle: across² ≤ r² and,
    from outside, along > 0).  IM-APF's "obstacle ahead" and v_formation's avoidance test."""
    along = (centers * direction).sum(axis=-1) / length
    across2 = np.maximum((centers * centers).sum(axis=-1) - along**2, 0.0)
    entry = np.maximum(along - np.sqrt(np.maximum(radii**2 - across2, 0.0)), 0.0)
    return along, across2, entry


def conflict_coefficient(t_c: np.ndarray, tau: float, conflict: np.ndarray) -> np.ndarray:
    """λ1 = cos(π/2 · clip(t_c/τ, 0, 1)) when a conflict is predicted, else 0 (seed 000 eq. λ1)."""
    return compiled.conflict_coefficient(t_c, tau, conflict)


def uav_conflicts(
    rel_position: np.ndarray, own_velocity: np.ndarray, nb_velocity: np.ndarray, valid: np.ndarray,
    safe_distance: float, tau: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """UAV–UAV conflict detection of seed 000 §2.2.1, for every agent × neighbor slot.

    1. Distance: conflict if ‖ξ_j − ξ_i‖ ≤ 2 L_safe (t_c = 0).
    2. Velocity obstacle: cone of radius 2 L_safe around ξ_j, half angle α0 = arcsin(2L_safe/‖r‖);
       threat if the relative velocity V_ij = v_i − v_j makes an angle α < α0 with r, confirmed if
       the time to the closest point of approach t_c = −(r·w)/‖w‖² (w = −V_ij) is below τ.
       (Seed 000 writes t_c = d_c/‖V_ij‖ with d_c the distance to the closest point of approach;
       that is the same time.)
    With r = ξ_j − ξ_i: t_c = max(0, r·V/‖V‖²), d_cpa = √(‖r‖² − (r·V)²/‖V‖²) (0 and ‖r‖ for
    V = 0), and α < α0 ⇔ approaching (r·V > 0) with d_cpa < 2 L_safe.
    Returns ``(conflict (N, K), t_c (N, K), d_cpa (N, K))``.
    """
    return compiled.uav_conflicts(rel_position, own_velocity, nb_velocity, valid, safe_distance, tau)


def obstacle_conflicts(
    clearance_along_path: np.ndarray, times: np.ndarray, safe_distance: float
) -> tuple[np.ndarray, np.ndarray]:
    """UAV–obstacle conflict detection of seed 000 §2.2.2 from the sampled predicted path.

    ``clearance_along_path (N, S, M)`` at sample ``times (S,)`` (times[0] = 0, the present).
    Conflict if d_obs ≤ L_safe^obs now (t_c = 0) or at a sampled future time (t_c = the first).
    Returns ``(conflict (N, M), t_c (N, M))`` (t_c inf: no conflict).
    """
    return compiled.obstacle_conflicts(clearance_along_path, times, safe_distance)


def regulating_force(
    f_rep1: np.ndarray, f_att: np.ndarray, epsilon: float, side: np.ndarray
) -> np.ndarray:
    """F_ct = ‖F¹_rep‖ n⊥ when π − θ_F ≤ ε (seed 000 §2.3.3), else 0.

    θ_F is the angle between the total away-from-obstacle repulsion F¹_rep and F_att; n⊥ is the
    horizontal unit vector perpendicular to F¹_rep on the ``side`` (+1 left, −1 right of it):
    n⊥ = (−u_y, u_x, 0)/‖·‖ of u = F¹_rep/‖F¹_rep‖, +y for a vertical F¹_rep.
    """
    return compiled.regulating_force(f_rep1, f_att, float(np.cos(np.pi - epsilon)), side)


def scan_points(heading: np.ndarray, radius: np.ndarray, step_deg: float = 3.0) -> np.ndarray:
    """The candidate points of :func:`virtual_target_scan`, ``(N, S, 3)`` relative: at distance
    ``radius`` clockwise from the heading in ``step_deg`` increments (seed 000 §2.3.4)."""
    angles = -np.deg2rad(np.arange(0.0, 360.0, step_deg))  # clockwise
    phi = heading[:, None] + angles[None, :]
    return np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=-1) * radius[:, None, None]


def virtual_target_scan(
    heading: np.ndarray, radius: np.ndarray, clearance_of: callable, influence: float, step_deg: float = 3.0
) -> tuple[np.ndarray, np.ndarray]:
    """Virtual target point for concave traps (seed 000 §2.3.4).

    From the UAV, at distance ``radius`` (the largest distance to the surrounding obstacles),
    scan directions clockwise from the current heading in ``step_deg`` increments
    (:func:`scan_points`); the first point outside the influence range of every obstacle is the
    target.  If none is, the point with the largest clearance is taken (our fallback).
    ``clearance_of(points (N, S, 3))`` returns the smallest clearance ``(N, S)`` of relative
    points.  Returns ``(targets (N, 3) relative, found (N,))``.
    """
    pts = scan_points(heading, radius, step_deg)
    clear = clearance_of(pts)  # (N, S)
    ok = clear >= influence
    found = ok.any(axis=1)
    pick = np.where(found, np.argmax(ok, axis=1), np.argmax(clear, axis=1))
    return pts[np.arange(pts.shape[0]), pick], found


def force_to_action(
    force: np.ndarray,
    heading: np.ndarray,
    gamma: np.ndarray,
    low: np.ndarray,
    high: np.ndarray,
    gamma_bounds: tuple[float, float],
    response_time: float | np.ndarray,
    force_saturation: float,
    turn_side: np.ndarray | None = None,
    speed: np.ndarray | None = None,
    speed_gain: float | np.ndarray = 1.0,
) -> np.ndarray:
    """Turn a force into a bounded command ζ = [v, ω, μ], normalised to [-1, 1] (seed 000 step 6).

    The UAV steers its heading and flight-path angle toward the force direction at the rates
    ω = Δφ / ``response_time``, μ = Δγ / ``response_time`` within the rate bounds (a first-order
    heading loop, ours: ``response_time`` = max(heading_time_constant, dt); dt turns onto the
    force within one step) and flies at
    v = v_max · min(1, ‖F‖ / force_saturation) · max(0, cos Δφ), floored at v_min, Δφ the heading
    error: it slows to turn toward a force behind it, and a vanishing force stalls it.
    ``turn_side`` (optional, ``(N,)`` floats, read and updated in place — the caller keeps it
    between steps, zeros at the start): a turn on the spot keeps its side until the force is
    within 90° of the heading, going the long way round if need be (ours: when the force lies
    near the tail, or depends on the heading as predicted conflicts do, the shortest turn can
    flip side every step and the UAV rocks in place for ever).  With ``speed`` (the airspeed now, ``(N,)``)
    and ``speed_gain`` < 1 the speed command goes that fraction of the way from the present
    speed to v (a first-order speed loop, ours).  ``response_time`` and ``speed_gain`` are a
    number or one per agent ``(N,)``.
    """
    n = force.shape[0]
    response = np.ascontiguousarray(np.broadcast_to(np.asarray(response_time, dtype=float), (n,)))
    if speed is None:
        now, gain = np.zeros(n), np.ones(n)
    else:
        now = speed
        gain = np.ascontiguousarray(np.broadcast_to(np.asarray(speed_gain, dtype=float), (n,)))
    keep = turn_side is not None
    return compiled.force_to_action(force, heading, gamma, turn_side if keep else _NO_TURN, keep, low, high,
                                    float(gamma_bounds[0]), float(gamma_bounds[1]), response, force_saturation,
                                    now, gain)

