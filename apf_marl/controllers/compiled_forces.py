"""Compiled kernels of the shared APF building blocks: the only implementation of the terms that
:mod:`apf_marl.controllers.forces` exposes (its doc strings give the formulas and their sources).

They are small and run everywhere — the Python controllers call them through ``forces`` and the
negotiated APF's kernel calls them directly — so they have no numpy twin; ``tests/test_compiled.py``
checks each against its formula written in numpy, bit for bit (``NUMBA_DISABLE_JIT=1`` runs
them as Python for a debugger).  Sums follow numpy's
order: a sum over the last, contiguous axis of a row is numpy's pairwise sum
(:func:`pairwise_sum`), a sum over another axis runs in index order from +0.0.  The
transcendental functions are the C library's, as :mod:`apf_marl._libm` applies them in the
reference.
"""

from __future__ import annotations

import math

import numpy as np

from apf_marl._jit import njit
from apf_marl.world.angles import wrap_angle_scalar
from apf_marl.world.compiled import maximum, minimum

__all__ = [
    "conflict_coefficient", "force_to_action", "goal_weighted_repulsion", "obstacle_conflicts",
    "pairwise_sum", "regulating_force", "uav_conflicts", "unit_rows",
]

_TINY = 1e-12
_HALF_PI = 0.5 * np.pi  # as numpy forms ``0.5 * np.pi * x``: the constant first


@njit
def pairwise_sum(a):
    """Numpy's sum of a contiguous 1-D array (its pairwise summation, blocks of 8, split above 128)."""
    n = a.shape[0]
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[i]
        return res
    if n <= 128:
        r0, r1, r2, r3, r4, r5, r6, r7 = a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]
        i = 8
        while i < n - n % 8:
            r0 += a[i]
            r1 += a[i + 1]
            r2 += a[i + 2]
            r3 += a[i + 3]
            r4 += a[i + 4]
            r5 += a[i + 5]
            r6 += a[i + 6]
            r7 += a[i + 7]
            i += 8
        res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
        while i < n:
            res += a[i]
            i += 1
        return res
    half = n // 2
    half -= half % 8
    return pairwise_sum(a[:half]) + pairwise_sum(a[half:])


@njit
def _sign(x: float) -> float:
    """``np.sign`` of a float (nan stays nan)."""
    if x > 0.0:
        return 1.0
    if x < 0.0:
        return -1.0
    return x  # ±0 or nan


@njit
def unit_rows(v):
    """:func:`forces.unit` of ``(R, 3)`` rows: unit vectors and norms."""
    n = v.shape[0]
    u = np.empty((n, 3))
    norm = np.empty(n)
    for i in range(n):
        s = math.sqrt(v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] + v[i, 2] * v[i, 2])
        d = maximum(s, _TINY)
        u[i, 0], u[i, 1], u[i, 2] = v[i, 0] / d, v[i, 1] / d, v[i, 2] / d
        norm[i] = s
    return u, norm


@njit
def goal_weighted_repulsion(away, distance, to_goal, power_n, power_n1, eta, influence, n, scale):
    """:func:`forces.goal_weighted_repulsion` with ``ρ_gⁿ`` and ``ρ_g^(n−1)`` given (``(N, 1)`` or
    ``(N, K)``, from numpy), ``to_goal`` ``(N, 1, 3)`` or ``(N, K, 3)`` and ``eta`` ``(N, K)``."""
    rows, slots = distance.shape
    f1 = np.empty((rows, slots, 3))
    f2 = np.empty((rows, slots, 3))
    rho0 = influence / scale
    half_n = 0.5 * n
    for i in range(rows):
        for k in range(slots):
            kg = k if to_goal.shape[1] > 1 else 0
            kp = k if power_n.shape[1] > 1 else 0
            rho = maximum(distance[i, k], 1e-3) / scale
            base = 1.0 / rho - 1.0 / rho0 if distance[i, k] <= influence else 0.0
            m1 = eta[i, k] * base * power_n[i, kp] / (rho * rho)
            m2 = half_n * eta[i, k] * (base * base) * power_n1[i, kp]
            for c in range(3):
                f1[i, k, c] = m1 * away[i, k, c]
                f2[i, k, c] = m2 * to_goal[i, kg, c]
    return f1, f2


@njit
def conflict_coefficient(t_c, tau, conflict):
    """:func:`forces.conflict_coefficient` of ``(N, K)`` times."""
    rows, slots = t_c.shape
    out = np.empty((rows, slots))
    for i in range(rows):
        for k in range(slots):
            if conflict[i, k]:
                out[i, k] = math.cos(_HALF_PI * minimum(maximum(t_c[i, k] / tau, 0.0), 1.0))
            else:
                out[i, k] = 0.0
    return out


@njit
def uav_conflicts(r, own_velocity, nb_velocity, valid, safe_distance, tau):
    """:func:`forces.uav_conflicts`: ``(conflict, t_c, d_cpa)``, each ``(N, K)``."""
    rows, slots = valid.shape
    conflict = np.empty((rows, slots), dtype=np.bool_)
    t_out = np.empty((rows, slots))
    d_out = np.empty((rows, slots))
    reach = 2.0 * safe_distance
    for i in range(rows):
        for k in range(slots):
            rx, ry, rz = r[i, k, 0], r[i, k, 1], r[i, k, 2]
            wx = own_velocity[i, 0] - nb_velocity[i, k, 0]
            wy = own_velocity[i, 1] - nb_velocity[i, k, 1]
            wz = own_velocity[i, 2] - nb_velocity[i, k, 2]
            rr = rx * rx + ry * ry + rz * rz
            dist = math.sqrt(rr)
            vv = wx * wx + wy * wy + wz * wz
            rv = 0.0 + rx * wx + ry * wy + rz * wz  # numpy's sums start at +0.0
            moving = vv > _TINY
            t_star = rv / maximum(vv, _TINY) if moving else 0.0
            t_c = maximum(t_star, 0.0)
            d_cpa = math.sqrt(maximum(rr - (rv * rv / maximum(vv, _TINY) if moving else 0.0), 0.0))
            near = dist <= reach
            in_cone = (rv > 0.0) and (d_cpa < reach)
            conflict[i, k] = valid[i, k] and (near or (in_cone and t_c < tau))
            t_out[i, k] = 0.0 if near else t_c
            d_out[i, k] = d_cpa
    return conflict, t_out, d_out


@njit
def obstacle_conflicts(clearance_along_path, times, safe_distance):
    """:func:`forces.obstacle_conflicts`: ``(conflict (N, M), t_c (N, M))``."""
    rows, samples, slots = clearance_along_path.shape
    conflict = np.zeros((rows, slots), dtype=np.bool_)
    t_c = np.full((rows, slots), np.inf)
    for i in range(rows):
        for k in range(slots):
            for s in range(samples):
                if clearance_along_path[i, s, k] <= safe_distance:
                    conflict[i, k] = True
                    t_c[i, k] = times[s]
                    break
    return conflict, t_c


@njit
def regulating_force(f_rep1, f_att, cos_limit, side):
    """:func:`forces.regulating_force` with ``cos_limit = np.cos(π − ε)`` given: ``(N, 3)``."""
    n = f_rep1.shape[0]
    u_rep, n_rep = unit_rows(f_rep1)
    u_att, n_att = unit_rows(f_att)
    out = np.zeros((n, 3))
    for i in range(n):
        cos_theta = 0.0 + u_rep[i, 0] * u_att[i, 0] + u_rep[i, 1] * u_att[i, 1] + u_rep[i, 2] * u_att[i, 2]
        if not ((n_rep[i] > _TINY) and (n_att[i] > _TINY) and (cos_theta <= cos_limit)):
            continue
        px, py = -u_rep[i, 1], u_rep[i, 0]
        s = math.sqrt(px * px + py * py + 0.0 * 0.0)
        d = maximum(s, _TINY)
        if s > _TINY:
            px, py, pz = px / d, py / d, 0.0 / d
        else:
            px, py, pz = 0.0, 1.0, 0.0
        mag = n_rep[i] * side[i]
        out[i, 0], out[i, 1], out[i, 2] = mag * px, mag * py, mag * pz
    return out


@njit
def force_to_action(force, heading, gamma, turn_side, keep_side, low, high, g_lo, g_hi, response_time,
                    force_saturation, speed, speed_gain):
    """:func:`forces.force_to_action`: the bounded command ``(N, 3)`` in [-1, 1] toward ``force``
    ``(N, 3)``; ``turn_side`` is read and updated in place when ``keep_side``; ``response_time`` and
    ``speed_gain`` are per agent ``(N,)``."""
    u, mag = unit_rows(force)
    n = force.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        horiz = math.sqrt(u[i, 0] * u[i, 0] + u[i, 1] * u[i, 1])
        phi_d = math.atan2(u[i, 1], u[i, 0]) if horiz > _TINY else heading[i]
        err = wrap_angle_scalar(phi_d - heading[i])
        if keep_side:
            ts = turn_side[i]
            behind = abs(err) > 0.5 * np.pi
            if behind and ts != 0.0 and _sign(err) != ts:
                err = err + ts * 2.0 * np.pi
            turn_side[i] = _sign(err) if behind else 0.0
        climb_to = math.atan2(u[i, 2], maximum(horiz, _TINY))
        gamma_d = minimum(maximum(climb_to, g_lo), g_hi) if mag[i] > _TINY else 0.0
        omega = minimum(maximum(err / response_time[i], low[1]), high[1])
        mu = minimum(maximum((gamma_d - gamma[i]) / response_time[i], low[2]), high[2])
        v = minimum(maximum(high[0] * minimum(1.0, mag[i] / force_saturation) * maximum(math.cos(err), 0.0),
                            low[0]), high[0])
        if speed_gain[i] < 1.0:
            v = minimum(maximum(speed[i] + (v - speed[i]) * speed_gain[i], low[0]), high[0])
        for c in range(3):
            z = v if c == 0 else (omega if c == 1 else mu)
            span = high[c] - low[c] if high[c] > low[c] else 1.0
            out[i, c] = minimum(maximum(2.0 * (z - low[c]) / span - 1.0, -1.0), 1.0)
    return out
