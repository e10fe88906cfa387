"""Compiled kernels of the negotiated APF's flow (used when :data:`apf_marl._jit.ENABLED`).

:func:`detect` is step 1 (with the criticality of step 2 and the nearest distances the gains of
step 5 need), :func:`negotiation` the decision of steps 2–4 and :func:`forces` the total force of
step 5 up to the direction step 6 steers to.  Each mirrors its numpy reference in
:mod:`apf_marl.controllers.negotiated_apf` operation for operation (see
:mod:`apf_marl.controllers.compiled_forces` for the rules), and ``tests/test_compiled.py`` checks
that the results are bit-identical; numpy's ``tanh``, ``exp`` and powers run between the kernels.
"""

from __future__ import annotations

import math

import numpy as np

from apf_marl._jit import njit
from apf_marl.controllers.compiled import slot_closest, slot_distance
from apf_marl.controllers.compiled_forces import (
    command,
    command_directions,
    conflict_coefficient,
    goal_weighted_repulsion,
    obstacle_conflicts,
    pairwise_sum,
    regulating_force,
    uav_conflicts,
    unit_rows,
)
from apf_marl.world.compiled import maximum, minimum

__all__ = ["action", "criticality", "detect", "forces", "negotiation"]


@njit
def criticality(nb_position, velocity, nb_velocity, uav_conflict):
    """E_i = Σ_j R_ij over conflicting neighbours (seed 000 §2.3.5), as
    :func:`apf_marl.controllers.negotiated_apf.criticality` computes it: ``(N,)``."""
    rows, slots = uav_conflict.shape
    weighted = np.empty(slots)
    out = np.empty(rows)
    for i in range(rows):
        for k in range(slots):
            dx, dy, dz = -nb_position[i, k, 0], -nb_position[i, k, 1], -nb_position[i, k, 2]
            wx = velocity[i, 0] - nb_velocity[i, k, 0]
            wy = velocity[i, 1] - nb_velocity[i, k, 1]
            wz = velocity[i, 2] - nb_velocity[i, k, 2]
            dv = 0.0 + dx * wx + dy * wy + dz * wz
            threat = math.sqrt(dx * dx + dy * dy + dz * dz) - dv if dv < 0.0 else 0.0
            weighted[k] = threat * (1.0 if uav_conflict[i, k] else 0.0)
        out[i] = pairwise_sum(weighted)
    return out


@njit
def negotiation(uav_conflict, uav_tc, e_msg, nb_message, nb_age, token, high_warning_time, dt):
    """Steps 2–4's decision, as :func:`apf_marl.controllers.negotiated_apf.negotiation` takes it:
    ``(resolve (N, K), intent (N,))``."""
    rows, slots = uav_conflict.shape
    resolve = np.empty((rows, slots), dtype=np.bool_)
    intent = np.empty(rows)
    for i in range(rows):
        any_resolve = False
        for k in range(slots):
            conflict = uav_conflict[i, k]
            high = conflict and uav_tc[i, k] <= high_warning_time
            low = conflict and not high
            nb_e, nb_token = nb_message[i, k, 0], nb_message[i, k, 2]
            engaged = nb_e > 0.0
            tie = abs(nb_e - e_msg[i]) <= 1e-3
            outranked = engaged and ((nb_e > e_msg[i] + 1e-3) or (tie and nb_token > token[i]))
            round_trip = 2.0 * (nb_age[i, k] + dt)
            can_wait = (uav_tc[i, k] - high_warning_time) > round_trip
            yield_to = low and (outranked or (not engaged and can_wait))
            resolve[i, k] = conflict and not yield_to
            any_resolve = any_resolve or resolve[i, k]
        intent[i] = 1.0 if any_resolve else -1.0
    return resolve, intent


@njit
def _row_min(values):
    """``np.min(values, axis=1, initial=np.inf)`` of ``(N, M)``."""
    out = np.empty(values.shape[0])
    for i in range(values.shape[0]):
        best = np.inf
        for k in range(values.shape[1]):
            best = minimum(best, values[i, k])
        out[i] = best
    return out


@njit
def _neighbour_distances(nb_position, nb_valid):
    """``forces.unit(−nb_position)`` with invalid slots at distance inf: ``(away, distance)``."""
    rows, slots = nb_valid.shape
    away, norm = unit_rows((-nb_position).reshape(rows * slots, 3))
    distance = norm.reshape(rows, slots)
    for i in range(rows):
        for k in range(slots):
            if not nb_valid[i, k]:
                distance[i, k] = np.inf
    return away.reshape(rows, slots, 3), distance


@njit
def detect(heading, gamma, velocity, speed, goal_distance, nb_position, nb_velocity, nb_valid, times,
           prediction_speed, safe_distance, tau, d1_obstacle, d1_uav, tables):
    """:func:`apf_marl.controllers.negotiated_apf.detect`: ``(path, obstacle conflict, its t_c,
    UAV conflict, its t_c, criticality, clearance, closest points, gain exponent for obstacles,
    for UAVs)``; ``tables`` are :meth:`SlotGeometry.kernel_tables`."""
    n, samples = speed.shape[0], times.shape[0]
    path = np.empty((n, samples, 3))
    beyond = np.empty((n, samples), dtype=np.bool_)
    for i in range(n):
        cg = math.cos(gamma[i])
        boost = maximum(prediction_speed - speed[i], 0.0)
        vx = velocity[i, 0] + cg * math.cos(heading[i]) * boost
        vy = velocity[i, 1] + cg * math.sin(heading[i]) * boost
        vz = velocity[i, 2] + math.sin(gamma[i]) * boost
        pred_speed = maximum(maximum(speed[i], 1e-6), prediction_speed)
        reach = goal_distance[i] + safe_distance
        for s in range(samples):
            path[i, s, 0], path[i, s, 1], path[i, s, 2] = vx * times[s], vy * times[s], vz * times[s]
            beyond[i, s] = pred_speed * times[s] > reach
    clear_path = slot_distance(path, *tables)
    for i in range(n):
        for s in range(samples):
            if beyond[i, s]:
                clear_path[i, s, :] = np.inf
    obs_conflict, obs_tc = obstacle_conflicts(clear_path, times, safe_distance)
    uav_conflict, uav_tc, _ = uav_conflicts(nb_position, velocity, nb_velocity, nb_valid, safe_distance, tau)
    crit = criticality(nb_position, velocity, nb_velocity, uav_conflict)
    clearance, closest = slot_closest(*tables)
    _, nb_distance = _neighbour_distances(nb_position, nb_valid)
    gain_obs, gain_uav = _row_min(clearance), _row_min(nb_distance)
    for i in range(n):
        gain_obs[i] = minimum(gain_obs[i], d1_obstacle) / d1_obstacle
        gain_uav[i] = minimum(gain_uav[i], d1_uav) / d1_uav
    return path, obs_conflict, obs_tc, uav_conflict, uav_tc, crit, clearance, closest, gain_obs, gain_uav


@njit
def _sum_slots(f, out):
    """``out + f.sum(axis=1)`` of ``(N, K, 3)``, numpy's order (from +0.0, slot by slot)."""
    for i in range(f.shape[0]):
        for c in range(3):
            acc = 0.0
            for k in range(f.shape[1]):
                acc += f[i, k, c]
            out[i, c] = out[i, c] + acc


@njit
def forces(target, unit_exponent, power_n, power_n1, clearance, closest, obs_conflict, obs_tc, k_rep, e_obs,
           nb_position, nb_valid, uav_tc, resolve, e_uav, k_att, scale, tau, influence_obstacle, influence_uav, n,
           cos_limit, side):
    """Step 5 of :meth:`apf_marl.controllers.negotiated_apf.NegotiatedApf._command` (the total
    force) and the first half of step 6: ``forces.command_directions`` of the total.  With
    ``unit_exponent`` (n = 1) the powers ρ_g¹ = ρ_g and ρ_g⁰ = 1 are formed here, otherwise
    ``power_n`` and ``power_n1`` ``(N, 1)`` come from numpy; so do the gains' exponentials
    ``e_obs``, ``e_uav`` (k = k_rep·e)."""
    rows = target.shape[0]
    u_target = np.empty((rows, 1, 3))
    f_att = np.empty((rows, 3))
    t_dist = np.empty(rows)
    if unit_exponent:
        power_n = np.empty((rows, 1))
        power_n1 = np.ones((rows, 1))
    for i in range(rows):
        t_dist[i] = math.sqrt(target[i, 0] * target[i, 0] + target[i, 1] * target[i, 1] + target[i, 2] * target[i, 2])
        if unit_exponent:
            power_n[i, 0] = t_dist[i] / scale
        d = maximum(t_dist[i], 1e-12)
        for c in range(3):
            u_target[i, 0, c] = target[i, c] / d
            f_att[i, c] = k_att * target[i, c] / scale
    m = clearance.shape[1]
    away, _ = unit_rows((-closest).reshape(rows * m, 3))
    lam = conflict_coefficient(obs_tc, tau, obs_conflict)
    eta = np.empty((rows, m))
    for i in range(rows):
        for k in range(m):
            eta[i, k] = (k_rep * e_obs[i]) * lam[i, k]
    f1, f2 = goal_weighted_repulsion(away.reshape(rows, m, 3), clearance, u_target, power_n, power_n1, eta,
                                     influence_obstacle, n, scale)
    f_rep1 = np.zeros((rows, 3))
    f_rep2 = np.zeros((rows, 3))
    _sum_slots(f1, f_rep1)
    _sum_slots(f2, f_rep2)
    slots = nb_valid.shape[1]
    if slots:
        away_nb, dist_nb = _neighbour_distances(nb_position, nb_valid)
        lam_u = conflict_coefficient(uav_tc, tau, resolve)
        eta_u = np.empty((rows, slots))
        for i in range(rows):
            for k in range(slots):
                eta_u[i, k] = (k_rep * e_uav[i]) * lam_u[i, k]
        g1, g2 = goal_weighted_repulsion(away_nb, dist_nb, u_target, power_n, power_n1, eta_u, influence_uav, n,
                                         scale)
        u1, u2 = np.zeros((rows, 3)), np.zeros((rows, 3))
        _sum_slots(g1, u1)
        _sum_slots(g2, u2)
        f_rep1, f_rep2 = f_rep1 + u1, f_rep2 + u2
    f_ct = regulating_force(f_rep1, f_att, cos_limit, np.full(rows, side))
    total = f_att + f_rep1 + f_rep2 + f_ct
    return command_directions(total)


@njit
def action(mag, horiz, heading_to, climb_to, heading, gamma, turn_side, low, high, g_lo, g_hi, dt, force_saturation,
           e_msg, intent, token, size):
    """The negotiated APF's float32 actions ``(N, size)``: the bounded command of step 6
    (``compiled_forces.command``, ``turn_side`` updated in place), then the message slots —
    tanh(E_i / scale), the intent and the priority token — and zeros."""
    cmd = command(mag, horiz, heading_to, climb_to, heading, gamma, turn_side, True, low, high, g_lo, g_hi, dt,
                  force_saturation)
    n = mag.shape[0]
    out = np.zeros((n, size), dtype=np.float32)
    for i in range(n):
        out[i, 0], out[i, 1], out[i, 2] = cmd[i, 0], cmd[i, 1], cmd[i, 2]
        out[i, 3], out[i, 4], out[i, 5] = e_msg[i], intent[i], token[i]
    return out
