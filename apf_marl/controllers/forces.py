"""APF building blocks shared by every variant (no variant re-implements a force).

All functions are vectorised over a leading agent axis and, where it applies, a slot axis
(neighbors K or obstacles M).  Normalisation used by every force here: distances are divided
by one length scale (``scale``; configs: ``length_scale`` = 100 m, seed 000's threshold d¹), so
the gains of seed 000 §3 (k_att = 1, k_rep = 40) act on dimensionless distances.  Forces are then
dimensionless too; only their direction and their size relative to each other matter.
"""

from __future__ import annotations

import numpy as np

from apf_marl import _jit, _libm
from apf_marl._fast import clip, stack_last
from apf_marl.controllers import compiled_forces as compiled

__all__ = [
    "attraction",
    "conflict_coefficient",
    "force_to_action",
    "goal_weighted_repulsion",
    "khatib_repulsion",
    "obstacle_conflicts",
    "regulating_force",
    "unit",
    "uav_conflicts",
    "virtual_target_scan",
]

_TINY = 1e-12
_NO_TURN = np.zeros(0)  # the kernel's turn_side when the caller keeps none


def unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors along the last axis and the norms (zero vectors stay zero)."""
    if _jit.ENABLED:
        u, n = compiled.unit_rows(v.reshape(-1, 3))
        return u.reshape(v.shape), n.reshape(v.shape[:-1])
    n = np.sqrt((v * v).sum(axis=-1))
    return v / np.maximum(n, _TINY)[..., None], n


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
    """
    rho_g = goal_distance / scale
    if _jit.ENABLED:
        eta = eta if np.shape(eta) == distance.shape else np.broadcast_to(eta, distance.shape)
        powers = _libm.power(rho_g, n), _libm.power(rho_g, n - 1.0)
        return compiled.goal_weighted_repulsion(away, distance, to_goal, *powers, eta, influence, n, scale)
    rho = np.maximum(distance, 1e-3) / scale
    rho0 = influence / scale
    inside = distance <= influence
    base = np.where(inside, 1.0 / rho - 1.0 / rho0, 0.0)
    f1 = eta * base * _libm.power(rho_g, n) / rho**2
    f2 = 0.5 * n * eta * base**2 * _libm.power(rho_g, n - 1.0)
    return f1[..., None] * away, f2[..., None] * to_goal


def conflict_coefficient(t_c: np.ndarray, tau: float, conflict: np.ndarray) -> np.ndarray:
    """λ1 = cos(π/2 · t_c/τ) when a conflict is predicted, else 0 (seed 000 eq. λ1)."""
    if _jit.ENABLED:
        return compiled.conflict_coefficient(t_c, tau, conflict)
    return np.where(conflict, np.cos(0.5 * np.pi * clip(t_c / tau, 0.0, 1.0)), 0.0)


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
    Returns ``(conflict (N, K), t_c (N, K), d_cpa (N, K))``.
    """
    if _jit.ENABLED:
        return compiled.uav_conflicts(rel_position, own_velocity, nb_velocity, valid, safe_distance, tau)
    r = rel_position
    v_rel = own_velocity[:, None, :] - nb_velocity  # V_ij
    dist = np.sqrt((r * r).sum(axis=-1))
    vv = (v_rel * v_rel).sum(axis=-1)
    rv = (r * v_rel).sum(axis=-1)
    t_star = np.where(vv > _TINY, rv / np.maximum(vv, _TINY), 0.0)
    t_c = np.maximum(t_star, 0.0)
    d_cpa = np.sqrt(np.maximum((r * r).sum(axis=-1) - np.where(vv > _TINY, rv**2 / np.maximum(vv, _TINY), 0.0), 0.0))
    reach = 2.0 * safe_distance
    in_cone = (rv > 0.0) & (d_cpa < reach)  # α < α0  ⇔  approaching and miss distance < 2 L_safe
    near = dist <= reach
    conflict = valid & (near | (in_cone & (t_c < tau)))
    t_c = np.where(near, 0.0, t_c)
    return conflict, t_c, d_cpa


def obstacle_conflicts(
    clearance_along_path: np.ndarray, times: np.ndarray, safe_distance: float
) -> tuple[np.ndarray, np.ndarray]:
    """UAV–obstacle conflict detection of seed 000 §2.2.2 from the sampled predicted path.

    ``clearance_along_path (N, S, M)`` at sample ``times (S,)`` (times[0] = 0, the present).
    Conflict if d_obs ≤ L_safe^obs now (t_c = 0) or at a sampled future time (t_c = the first).
    Returns ``(conflict (N, M), t_c (N, M))``.
    """
    if _jit.ENABLED:
        return compiled.obstacle_conflicts(clearance_along_path, times, safe_distance)
    hit = clearance_along_path <= safe_distance
    conflict = hit.any(axis=1)
    t_c = np.where(conflict, times[np.argmax(hit, axis=1)], np.inf)
    return conflict, t_c


def regulating_force(
    f_rep1: np.ndarray, f_att: np.ndarray, epsilon: float, side: np.ndarray
) -> np.ndarray:
    """F_ct = ‖F¹_rep‖ n⊥ when π − θ_F ≤ ε (seed 000 §2.3.3), else 0.

    θ_F is the angle between the total away-from-obstacle repulsion F¹_rep and F_att; n⊥ is the
    horizontal unit vector perpendicular to F¹_rep on the ``side`` (+1 left, −1 right of it).
    """
    if _jit.ENABLED:
        return compiled.regulating_force(f_rep1, f_att, float(np.cos(np.pi - epsilon)), side)
    u_rep, n_rep = unit(f_rep1)
    u_att, n_att = unit(f_att)
    cos_theta = (u_rep * u_att).sum(axis=-1)
    opposed = (n_rep > _TINY) & (n_att > _TINY) & (cos_theta <= np.cos(np.pi - epsilon))
    perp = stack_last(-u_rep[..., 1], u_rep[..., 0], np.zeros_like(u_rep[..., 0]))
    perp, n_perp = unit(perp)
    perp = np.where((n_perp > _TINY)[..., None], perp, np.array([0.0, 1.0, 0.0]))
    return np.where(opposed[..., None], (n_rep * side)[..., None] * perp, 0.0)


def virtual_target_scan(
    heading: np.ndarray, radius: np.ndarray, clearance_of: callable, influence: float, step_deg: float = 3.0
) -> tuple[np.ndarray, np.ndarray]:
    """Virtual target point for concave traps (seed 000 §2.3.4).

    From the UAV, at distance ``radius`` (the largest distance to the surrounding obstacles),
    scan directions clockwise from the current heading in ``step_deg`` increments; the first
    point outside the influence range of every obstacle is the target.  If none is, the point
    with the largest clearance is taken (our fallback).  ``clearance_of(points (N, S, 3))``
    returns the smallest clearance ``(N, S)`` of relative points.  Returns
    ``(targets (N, 3) relative, found (N,))``.
    """
    angles = -np.deg2rad(np.arange(0.0, 360.0, step_deg))  # clockwise
    phi = heading[:, None] + angles[None, :]
    pts = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=-1) * radius[:, None, None]
    clear = clearance_of(pts)  # (N, S)
    ok = clear >= influence
    found = ok.any(axis=1)
    pick = np.where(found, np.argmax(ok, axis=1), np.argmax(clear, axis=1))
    return pts[np.arange(pts.shape[0]), pick], found


def _heading_error(force: np.ndarray, heading: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit force, its norm and the heading error to it in [−π, π) (0 for a vertical/zero force)."""
    u, mag = unit(force)
    horiz = np.sqrt(u[..., 0] ** 2 + u[..., 1] ** 2)
    phi_d = np.where(horiz > _TINY, _libm.arctan2(u[..., 1], u[..., 0]), heading)
    err = np.mod(phi_d - heading + np.pi, 2 * np.pi) - np.pi
    return u, mag, err


def _keep_turn_side(err: np.ndarray, turn_side: np.ndarray) -> np.ndarray:
    """Heading error with a turn on the spot kept on its side, and ``turn_side`` updated.

    A UAV whose force points more than 90° off its heading slows to v_min and turns toward it.
    When the force lies near the tail, or when the force itself depends on the heading
    (obstacle conflicts are predicted along it), the shortest turn can flip side from step to
    step and the UAV rocks in place for ever.  So the side a turn on the spot starts on (±1 in
    ``turn_side``, 0 = none) is kept, going the long way round if need be, until the force is
    within 90° of the heading again (ours; no seed gives a rule).
    """
    behind = np.abs(err) > 0.5 * np.pi
    against = behind & (turn_side != 0) & (np.sign(err) != turn_side)
    err = np.where(against, err + turn_side * 2.0 * np.pi, err)
    turn_side[...] = np.where(behind, np.sign(err), 0.0)
    return err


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
    within 90° of the heading (see ``_keep_turn_side``).  With ``speed`` (the airspeed now, ``(N,)``)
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
    if _jit.ENABLED:
        keep = turn_side is not None
        return compiled.force_to_action(force, heading, gamma, turn_side if keep else _NO_TURN, keep, low, high,
                                        float(gamma_bounds[0]), float(gamma_bounds[1]), response,
                                        force_saturation, now, gain)
    u, mag, err = _heading_error(force, heading)
    if turn_side is not None:
        err = _keep_turn_side(err, turn_side)
    horiz = np.sqrt(u[..., 0] ** 2 + u[..., 1] ** 2)
    gamma_d = clip(_libm.arctan2(u[..., 2], np.maximum(horiz, _TINY)), *gamma_bounds)
    gamma_d = np.where(mag > _TINY, gamma_d, 0.0)
    omega = clip(err / response, low[1], high[1])
    mu = clip((gamma_d - gamma) / response, low[2], high[2])
    v = clip(high[0] * np.minimum(1.0, mag / force_saturation) * np.maximum(np.cos(err), 0.0), low[0], high[0])
    v = np.where(gain < 1.0, clip(now + (v - now) * gain, low[0], high[0]), v)
    zeta = stack_last(v, omega, mu)
    span = np.where(high > low, high - low, 1.0)
    return clip(2.0 * (zeta - low) / span - 1.0, -1.0, 1.0)

