"""Compiled kernels of the negotiated APF's flow (used when :data:`apf_marl._jit.ENABLED`).

:func:`detect` is step 1 (with the criticality of step 2 and the nearest distances the gains of
step 5 need), :func:`negotiation` the decision of steps 2–4, :func:`plan` both with the virtual
targets' release and the trap test, :func:`forces` the total force of step 5 and :func:`action`
step 6 with the message slots; :func:`act` runs them all in one call.  Each mirrors its numpy
reference in :mod:`apf_marl.controllers.negotiated_apf` operation for operation (see
:mod:`apf_marl.controllers.compiled_forces` for the rules), and ``tests/test_compiled.py`` checks
that the results are bit-identical.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from apf_marl._jit import njit
from apf_marl.controllers.compiled import (
    THREADS_MIN_AGENTS, perception, slot_closest, slot_distance, slot_distance_moving, slot_distance_moving_threads,
)
from apf_marl.controllers.compiled_forces import (
    conflict_coefficient,
    force_to_action,
    goal_weighted_repulsion,
    obstacle_conflicts,
    pairwise_sum,
    regulating_force,
    uav_conflicts,
    unit_rows,
)
from apf_marl.world.compiled import maximum, minimum
from apf_marl.world.obstacles import U_SHAPE

__all__ = [
    "CommandSettings", "Detection", "NegotiatedMemory", "NegotiatedParams", "ObservationSlots", "Plan",
    "act", "action", "criticality", "detect", "forces", "negotiation", "plan",
]


class NegotiatedParams(NamedTuple):
    """``NegotiatedApf.kernel_params``: the planning section of configs/apf_seed000.yaml, the
    force parameters and what the controller derives (docs/controllers/negotiated_apf.md)."""

    prediction_speed: float
    safe_distance: float  # obstacle conflicts: L_safe + safety_margin
    tau: float
    d1_obstacle: float
    d1_uav: float
    criticality_scale: float
    high_warning_time: float
    virtual_target_release: float
    stall_distance: float
    k_rep: float
    k_att: float
    length_scale: float
    influence_obstacle: float
    influence_uav: float
    goal_exponent: float
    regulating_cos: float  # cos(π − ε)
    regulating_side: float
    force_saturation: float
    v_max: float
    safe_uav: float  # UAV conflicts: the scenario's L_safe
    direct_in_uav_conflict: float  # 1: no command lag while a UAV conflict lasts
    predict_obstacle_motion: float  # 1: obstacle conflicts on the path against obstacles moving at their velocity


class ObservationSlots(NamedTuple):
    """Where the neighbor and obstacle blocks start in an observation, and their slot counts."""

    nb_start: int
    n_neighbors: int
    ob_start: int
    n_obstacles: int
    message_size: int


class NegotiatedMemory(NamedTuple):
    """The per-agent memory arrays (``RowMemory``), updated in place by :func:`act`."""

    token: np.ndarray  # priority token
    target: np.ndarray  # (rows, 3) virtual target, absolute
    active: np.ndarray  # holds a virtual target
    anchor: np.ndarray  # (rows, 3) the stall test's anchor
    anchored: np.ndarray  # the anchor is set
    age: np.ndarray  # steps since the anchor was set
    turn: np.ndarray  # side of the current turn (turn memory)


class CommandSettings(NamedTuple):
    """The command's bounds and loops (``forces.force_to_action``)."""

    low: np.ndarray  # (3,)
    high: np.ndarray  # (3,)
    gamma_min: float
    gamma_max: float
    dt: float
    response_time: float  # heading loop time constant, s (max(heading_time_constant, dt))
    speed_gain: float  # speed loop gain per step (min(1, dt / speed_time_constant))
    action_size: int


class Detection(NamedTuple):
    """Step 1's findings: the fields of ``negotiated_apf.Conflicts``, in its order."""

    path: np.ndarray
    obstacle: np.ndarray
    obstacle_time: np.ndarray
    uav: np.ndarray
    uav_time: np.ndarray
    criticality: np.ndarray
    clearance: np.ndarray
    closest: np.ndarray
    gain_obstacle: np.ndarray
    gain_uav: np.ndarray


class Plan(NamedTuple):
    """What :func:`plan` decides (steps 1–4, the virtual targets' release, the trap test) and the
    stall test's new anchors and ages for the memory."""

    found: Detection
    e_msg: np.ndarray
    token: np.ndarray
    resolve: np.ndarray
    intent: np.ndarray
    vt_active: np.ndarray
    vt_rel: np.ndarray
    trap: np.ndarray
    anchor: np.ndarray
    age: np.ndarray


@njit
def criticality(nb_position, velocity, nb_velocity, uav_conflict):
    """E_i = Σ_j R_ij over conflicting neighbors (seed 000 §2.3.5), as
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
def announced_plans(nb_position, velocity, nb_velocity, nb_valid, nb_message, v_max, safe_distance, tau):
    """:func:`apf_marl.controllers.negotiated_apf.announced_plans`: ``(has_plan, plan_clear)``, each
    ``(N, K)``."""
    rows, slots = nb_valid.shape
    has_plan = np.empty((rows, slots), dtype=np.bool_)
    plan_velocity = np.empty((rows, slots, 3))
    for i in range(rows):
        for k in range(slots):
            has_plan[i, k] = nb_valid[i, k] and nb_message[i, k, 3] >= 0.0
            speed = nb_message[i, k, 3] * v_max
            angle = nb_message[i, k, 1] * np.pi
            plan_velocity[i, k, 0] = speed * math.cos(angle)
            plan_velocity[i, k, 1] = speed * math.sin(angle)
            plan_velocity[i, k, 2] = nb_velocity[i, k, 2]
    conflict, _, _ = uav_conflicts(nb_position, velocity, plan_velocity, has_plan, safe_distance, tau)
    plan_clear = np.empty((rows, slots), dtype=np.bool_)
    for i in range(rows):
        for k in range(slots):
            plan_clear[i, k] = has_plan[i, k] and not conflict[i, k]
    return has_plan, plan_clear


@njit
def negotiation(uav_conflict, uav_tc, e_msg, nb_message, nb_age, token, high_warning_time, dt, plan_clear):
    """Steps 2–4's decision, as :func:`apf_marl.controllers.negotiated_apf.negotiation` takes it:
    ``(resolve (N, K), resolving (N,))``."""
    rows, slots = uav_conflict.shape
    resolve = np.empty((rows, slots), dtype=np.bool_)
    intent = np.empty(rows, dtype=np.bool_)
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
            planned = outranked and plan_clear[i, k] and uav_tc[i, k] > 0.0
            yield_to = planned or (low and (outranked or (not engaged and can_wait)))
            resolve[i, k] = conflict and not yield_to
            any_resolve = any_resolve or resolve[i, k]
        intent[i] = any_resolve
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
def _neighbor_distances(nb_position, nb_valid):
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
           prediction_speed, safe_distance, safe_uav, tau, d1_obstacle, d1_uav, tables, moving):
    """:func:`apf_marl.controllers.negotiated_apf.detect`: ``(path, obstacle conflict, its t_c,
    UAV conflict, its t_c, criticality, clearance, closest points, gain exponent for obstacles,
    for UAVs)`` as a :class:`Detection`; ``tables`` are :meth:`SlotGeometry.kernel_tables`."""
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
    if n >= THREADS_MIN_AGENTS:  # a large swarm: the agents over numba's threads (the same bits)
        clear_path = slot_distance_moving_threads(path, times if moving else np.zeros(samples), tables)
    else:
        clear_path = slot_distance_moving(path, times, tables) if moving else slot_distance(path, tables)
    for i in range(n):
        for s in range(samples):
            if beyond[i, s]:
                clear_path[i, s, :] = np.inf
    obs_conflict, obs_tc = obstacle_conflicts(clear_path, times, safe_distance)
    uav_conflict, uav_tc, _ = uav_conflicts(nb_position, velocity, nb_velocity, nb_valid, safe_uav, tau)
    crit = criticality(nb_position, velocity, nb_velocity, uav_conflict)
    clearance, closest = slot_closest(tables)
    _, nb_distance = _neighbor_distances(nb_position, nb_valid)
    gain_obs, gain_uav = _row_min(clearance), _row_min(nb_distance)
    for i in range(n):
        gain_obs[i] = minimum(gain_obs[i], d1_obstacle) / d1_obstacle
        gain_uav[i] = minimum(gain_uav[i], d1_uav) / d1_uav
    return Detection(path, obs_conflict, obs_tc, uav_conflict, uav_tc, crit, clearance, closest, gain_obs, gain_uav)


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
def _gains(k_rep, gain, lam):
    """η per slot ``(N, K)``: the adaptive gain k_rep·exp(``gain``) (§2.3.2) times λ1 ``lam``."""
    out = np.empty(lam.shape)
    for i in range(lam.shape[0]):
        k = k_rep * math.exp(gain[i])
        for j in range(lam.shape[1]):
            out[i, j] = k * lam[i, j]
    return out


@njit
def forces(target, clearance, closest, obs_conflict, obs_tc, gain_obs, nb_position, nb_valid, uav_tc, resolve,
           gain_uav, k_rep, k_att, scale, tau, influence_obstacle, influence_uav, n, cos_limit, side):
    """Step 5 of :meth:`apf_marl.controllers.negotiated_apf.NegotiatedApf._command`: the total
    force ``(N, 3)`` toward the relative ``target``, with the adaptive gains k_rep·exp(``gain_*``)."""
    rows = target.shape[0]
    u_target = np.empty((rows, 1, 3))
    f_att = np.empty((rows, 3))
    power_n = np.empty((rows, 1))
    power_n1 = np.empty((rows, 1))
    for i in range(rows):
        t_dist = math.sqrt(target[i, 0] * target[i, 0] + target[i, 1] * target[i, 1] + target[i, 2] * target[i, 2])
        rho_g = t_dist / scale
        power_n[i, 0], power_n1[i, 0] = rho_g**n, rho_g ** (n - 1.0)
        d = maximum(t_dist, 1e-12)
        for c in range(3):
            u_target[i, 0, c] = target[i, c] / d
            f_att[i, c] = k_att * target[i, c] / scale
    m = clearance.shape[1]
    away, _ = unit_rows((-closest).reshape(rows * m, 3))
    eta = _gains(k_rep, gain_obs, conflict_coefficient(obs_tc, tau, obs_conflict))
    f1, f2 = goal_weighted_repulsion(away.reshape(rows, m, 3), clearance, u_target, power_n, power_n1, eta,
                                     influence_obstacle, n, scale)
    f_rep1 = np.zeros((rows, 3))
    f_rep2 = np.zeros((rows, 3))
    _sum_slots(f1, f_rep1)
    _sum_slots(f2, f_rep2)
    slots = nb_valid.shape[1]
    if slots:
        away_nb, dist_nb = _neighbor_distances(nb_position, nb_valid)
        eta_u = _gains(k_rep, gain_uav, conflict_coefficient(uav_tc, tau, resolve))
        g1, g2 = goal_weighted_repulsion(away_nb, dist_nb, u_target, power_n, power_n1, eta_u, influence_uav, n,
                                         scale)
        u1, u2 = np.zeros((rows, 3)), np.zeros((rows, 3))
        _sum_slots(g1, u1)
        _sum_slots(g2, u2)
        f_rep1, f_rep2 = f_rep1 + u1, f_rep2 + u2
    f_ct = regulating_force(f_rep1, f_att, cos_limit, np.full(rows, side))
    return f_att + f_rep1 + f_rep2 + f_ct


@njit
def command_loops(uav_conflict, response_time, speed_gain, dt, direct_in_conflict):
    """Per agent: the heading loop's response time and the speed loop's gain, both direct (dt, 1)
    for an agent with a UAV conflict when ``direct_in_conflict`` (see ``NegotiatedApf``)."""
    n = uav_conflict.shape[0]
    response, gain = np.empty(n), np.empty(n)
    for i in range(n):
        engaged = False
        for k in range(uav_conflict.shape[1]):
            engaged = engaged or uav_conflict[i, k]
        direct = engaged and direct_in_conflict > 0.0
        response[i] = dt if direct else response_time
        gain[i] = 1.0 if direct else speed_gain
    return response, gain


@njit
def action(total, heading, gamma, turn_side, low, high, g_lo, g_hi, response_time, force_saturation, speed,
           speed_gain, e_msg, intent, token, size):
    """The negotiated APF's float32 actions ``(N, size)``: the bounded command of step 6 toward
    the force ``total`` (``turn_side`` updated in place), then the message slots — tanh(E_i /
    scale), the planned heading / π, the priority token, the planned speed / v_max (−1: no plan,
    ``intent`` false) — and zeros."""
    cmd = force_to_action(total, heading, gamma, turn_side, True, low, high, g_lo, g_hi, response_time,
                          force_saturation, speed, speed_gain)
    n = total.shape[0]
    out = np.zeros((n, size), dtype=np.float32)
    for i in range(n):
        out[i, 0], out[i, 1], out[i, 2] = cmd[i, 0], cmd[i, 1], cmd[i, 2]
        out[i, 3], out[i, 5] = e_msg[i], token[i]
        if intent[i]:  # the plan: the force's course and the commanded speed
            horiz = math.sqrt(total[i, 0] * total[i, 0] + total[i, 1] * total[i, 1])
            course = math.atan2(total[i, 1], total[i, 0]) if horiz > 1e-12 else heading[i]
            out[i, 4], out[i, 6] = course / np.pi, (cmd[i, 0] + 1.0) * 0.5
        else:
            out[i, 4], out[i, 6] = 0.0, -1.0
    return out


@njit
def _u_cavity_any(path, kind, tables):
    """``u_cavity_mask(path, p).any(axis=1)``: whether a point of each agent's predicted path
    ``(N, S, 3)`` lies in the cavity of a sensed U-shape, ``(N,)``."""
    center, half_height, valid = tables.center, tables.half_height, tables.valid
    box_half, box_cos, box_sin = tables.box_half, tables.box_cos, tables.box_sin
    n, samples, m = path.shape[0], path.shape[1], valid.shape[1]
    out = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        for k in range(m):
            if not (valid[i, k] and kind[i, k] == U_SHAPE):
                continue
            c, s = box_cos[i, k, 0], box_sin[i, k, 0]
            depth = 2.0 * (box_half[i, k, 1, 0] + box_half[i, k, 0, 0])  # arm length + base thickness
            width = 2.0 * box_half[i, k, 0, 1]
            thick = 2.0 * box_half[i, k, 0, 0]
            for j in range(samples):
                rx, ry = path[i, j, 0] - center[i, k, 0], path[i, j, 1] - center[i, k, 1]
                rz = path[i, j, 2] - center[i, k, 2]
                lx, ly = c * rx + s * ry, c * ry - s * rx
                if (lx > -depth / 2 + thick and lx < depth / 2 and abs(ly) < width / 2 - thick
                        and abs(rz) <= half_height[i, k]):
                    out[i] = True
    return out


@njit
def plan(sensed, times, rows, memory, window, prm, dt):
    """:meth:`apf_marl.controllers.negotiated_apf.NegotiatedApf._plan`: steps 1–4, the release of
    reached virtual targets and the trap test, from ``sensed`` (``compiled.Sensed``), reading the
    memory (rows ``rows`` of :class:`NegotiatedMemory`) and writing nothing; ``prm`` is
    :class:`NegotiatedParams`.  Returns a :class:`Plan`."""
    p = sensed
    found = detect(p.heading, p.gamma, p.velocity, p.speed, p.goal_distance, p.nb_position, p.nb_velocity,
                   p.nb_valid, times, prm.prediction_speed, prm.safe_distance, prm.safe_uav, prm.tau,
                   prm.d1_obstacle, prm.d1_uav, p.tables, prm.predict_obstacle_motion > 0.5)
    n = p.speed.shape[0]
    e_msg, token = np.empty(n), np.empty(n)
    for i in range(n):
        e_msg[i] = math.tanh(found.criticality[i] / prm.criticality_scale)
        token[i] = memory.token[rows[i]]
    _, plan_clear = announced_plans(p.nb_position, p.velocity, p.nb_velocity, p.nb_valid, p.nb_message, prm.v_max,
                                    prm.safe_uav, prm.tau)
    resolve, intent = negotiation(found.uav, found.uav_time, e_msg, p.nb_message, p.nb_age, token,
                                  prm.high_warning_time, dt, plan_clear)
    position = p.position
    vt_active = np.empty(n, dtype=np.bool_)
    vt_rel = np.empty((n, 3))
    trap = np.zeros(n, dtype=np.bool_)
    anchor, age = np.empty((n, 3)), np.empty(n, dtype=np.int64)
    for i in range(n):
        r = rows[i]
        for c in range(3):
            vt_rel[i, c] = memory.target[r, c] - position[i, c]
        reach = math.sqrt(vt_rel[i, 0] * vt_rel[i, 0] + vt_rel[i, 1] * vt_rel[i, 1] + vt_rel[i, 2] * vt_rel[i, 2])
        vt_active[i] = memory.active[r] and not reach <= prm.virtual_target_release
        # the stall test (NegotiatedApf._stalled)
        anchor[i, :] = memory.anchor[r, :] if memory.anchored[r] else position[i, :]
        age[i] = (memory.age[r] if memory.anchored[r] else 0) + 1
        if age[i] >= window:
            dx, dy, dz = position[i, 0] - anchor[i, 0], position[i, 1] - anchor[i, 1], position[i, 2] - anchor[i, 2]
            trap[i] = math.sqrt(dx * dx + dy * dy + dz * dz) < prm.stall_distance
            anchor[i, :] = position[i, :]
            age[i] = 0
    if p.has_box:
        cavity = _u_cavity_any(found.path, p.kind, p.tables)
        for i in range(n):
            trap[i] = (not vt_active[i] and cavity[i]) or trap[i]
    return Plan(found, e_msg, token, resolve, intent, vt_active, vt_rel, trap, anchor, age)


@njit
def act(obs, slots, times, rows, memory, window, prm, cmd):
    """:meth:`apf_marl.controllers.negotiated_apf.NegotiatedApf.act_batch` from the observations
    ``(N, size)`` (``slots``: :class:`ObservationSlots`): the perception (``compiled.perception``),
    :func:`plan`, then, unless an agent is trapped and must scan for a virtual target (in Python),
    the memory (:class:`NegotiatedMemory`, in place) and steps 5–6 (``cmd``: :class:`CommandSettings`).
    Returns ``(done, actions (N, size) float32)``: with an agent trapped, ``(False, empty)`` and
    nothing written (the caller runs :func:`plan` again).  Only the two are returned because numba
    boxes each returned array (~1 µs apiece).  Python passes the named tuples as plain tuples
    (``world/compiled.py``'s module doc says why); they are named again here."""
    slots, memory, prm, cmd = ObservationSlots(*slots), NegotiatedMemory(*memory), NegotiatedParams(*prm), \
        CommandSettings(*cmd)
    p = perception(obs, slots.nb_start, slots.n_neighbors, slots.ob_start, slots.n_obstacles, slots.message_size,
                   True)
    planned = plan(p, times, rows, memory, window, prm, cmd.dt)
    found = planned.found
    n = p.speed.shape[0]
    if planned.trap.any():
        return False, np.zeros((0, cmd.action_size), dtype=np.float32)
    target = np.empty((n, 3))
    turn = np.empty(n)
    vt_active, vt_rel = planned.vt_active, planned.vt_rel
    for i in range(n):
        r = rows[i]
        memory.anchor[r, :] = planned.anchor[i, :]
        memory.age[r] = planned.age[i]
        memory.anchored[r] = True
        memory.active[r] = vt_active[i]
        for c in range(3):
            memory.target[r, c] = p.position[i, c] + vt_rel[i, c] if vt_active[i] else 0.0
            target[i, c] = vt_rel[i, c] if vt_active[i] else p.goal[i, c]
        turn[i] = memory.turn[r]
    total = forces(target, found.clearance, found.closest, found.obstacle, found.obstacle_time, found.gain_obstacle,
                   p.nb_position, p.nb_valid, found.uav_time, planned.resolve, found.gain_uav, prm.k_rep, prm.k_att,
                   prm.length_scale, prm.tau, prm.influence_obstacle, prm.influence_uav, prm.goal_exponent,
                   prm.regulating_cos, prm.regulating_side)
    response, gain = command_loops(found.uav, cmd.response_time, cmd.speed_gain, cmd.dt, prm.direct_in_uav_conflict)
    out = action(total, p.heading, p.gamma, turn, cmd.low, cmd.high, cmd.gamma_min, cmd.gamma_max, response,
                 prm.force_saturation, p.speed, gain, planned.e_msg, planned.intent, planned.token, cmd.action_size)
    for i in range(n):
        memory.turn[rows[i]] = turn[i]
    return True, out
