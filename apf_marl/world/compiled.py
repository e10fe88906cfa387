"""Compiled kernels of the world's per-step work (used when :data:`apf_marl._jit.ENABLED`).

Each kernel mirrors one numpy function operation for operation — the same products, sums in the
same order, the same libm calls — so its results are bit-identical to the reference it names
(``tests/test_compiled.py``).  A change to a reference must be made here too; the tests fail
until it is.  On a few UAVs numpy spends most of a step dispatching tiny array operations; a
loop over UAV–obstacle pairs costs a fraction of that.

Kernels take named tuples (:class:`ObstacleGeometry`, :class:`UavState`, ...).  Python passes
them as plain tuples, ``tuple(x)``, and the kernel names them again on entry (``UavState(*uav)``,
free in compiled code): numba types an exact tuple in its C dispatcher but a named one in Python,
which costs ~4 µs a world step.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from apf_marl._jit import njit
from apf_marl.slots import NB_POSITION, OB_CENTER, OB_CLEARANCE, OB_VELOCITY
from apf_marl.world.angles import wrap_angle_scalar
from apf_marl.world.grid import CellGrid, cell_of, first_ring, ring_bound, ring_cells, ring_covers
from apf_marl.world.grid import build as build_grid
from apf_marl.world.grid import centre_distance, close_pairs, nearest_distance

GRAVITY = 9.81
"""m/s², a coordinated turn's g (tan φ_b = ω v / g)."""

__all__ = [
    "FlightLimits", "ObstacleGeometry", "ObstacleMotion", "StepContext", "StepResult", "UavState",
    "advance", "bounds_and_obstacles", "broadcast_mask", "box_closest", "box_distance", "clearance_within",
    "deliver_packets", "queue_packets",
    "cylinder_closest", "cylinder_distance", "events", "first_entry", "fly", "ground_velocity", "integrate",
    "GRID_MIN_UAVS", "NO_PACKET", "broadcast_live", "last_packet", "maximum", "minimum", "neighbor_block_dense",
    "neighbor_block_grid", "separation",
    "neighbor_block", "obstacle_block", "pairwise_distance", "smallest", "step", "swept_obstacles", "swept_uavs",
]


class ObstacleGeometry(NamedTuple):
    """An obstacle field as the distance kernels read it (``ObstacleField.geometry``): the centres
    and bounding radii, then the primitive tables (a cylinder is one primitive, a box one box, a
    U-shape three boxes; docs/ARCHITECTURE.md)."""

    center: np.ndarray  # (n, 3) obstacle centres; a moving field updates them in place
    bound_radius: np.ndarray  # (n,) radius of the bounding sphere about the centre
    cyl_slot: np.ndarray  # (n,) row of the obstacle in the cylinder tables, −1: not a cylinder
    cyl_radius: np.ndarray  # (cylinders,)
    cyl_half_h: np.ndarray  # (cylinders,) half height
    box_slot: np.ndarray  # (n,) row of the obstacle in box_gather, −1: no boxes
    box_gather: np.ndarray  # (rows, 3) the obstacle's box primitives, −1: padding
    box_offset: np.ndarray  # (boxes, 3) primitive centre relative to the obstacle centre
    box_half: np.ndarray  # (boxes, 3) half extents in the primitive's frame
    box_cos: np.ndarray  # (boxes,) cos of the primitive's yaw
    box_sin: np.ndarray  # (boxes,) sin of the primitive's yaw


class ObstacleMotion(NamedTuple):
    """What :func:`advance` moves: obstacle velocities, half extents (for the reflection at the
    bounds) and the observation descriptor rows that carry centre and velocity."""

    moving: bool
    velocity: np.ndarray  # (n, 3)
    half_extent: np.ndarray  # (n, 3)
    descriptor: np.ndarray  # (n, 16)


class UavState(NamedTuple):
    """The UAVs' state arrays, updated in place by :func:`step`."""

    position: np.ndarray  # (N, 3)
    speed: np.ndarray  # (N,)
    heading: np.ndarray  # (N,)
    gamma: np.ndarray  # (N,) flight-path angle
    command: np.ndarray  # (N, 3) ζ = [v, ω, μ] of the last step
    message: np.ndarray  # (N, m) broadcast payload
    active: np.ndarray  # (N,) bool: still flying
    bank: np.ndarray  # (N,) a fixed wing's bank angle φ_b, tan φ_b = ω v / g (0 for rotary UAVs)


class FlightLimits(NamedTuple):
    """``kinematics.UavLimits`` as the kernels take it."""

    low: np.ndarray  # (3,) lower bounds of ζ
    high: np.ndarray  # (3,) upper bounds of ζ
    max_acceleration: float  # m/s², −1: no limit
    gamma_min: float
    gamma_max: float
    max_lateral_acceleration: float  # m/s², g tan φ_max of a fixed wing; −1: no limit
    max_bank_rate: float  # rad/s, how fast a fixed wing's bank angle may change; −1: no limit


class StepContext(NamedTuple):
    """A step's settings: time step, wind, bounds, goals and the UAV radius."""

    dt: float
    wind: np.ndarray  # (N, 3): each UAV's wind over this step
    bounds_min: np.ndarray  # (3,)
    bounds_max: np.ndarray  # (3,)
    goal: np.ndarray  # (N, 3), at the end of the step
    goal_shift: np.ndarray  # (N, 3), how far each goal moved during the step (0: fixed goals)
    goal_radius: float
    radius: float  # UAV radius
    clearance_horizon: float  # clearances are exact up to this distance


class StepResult(NamedTuple):
    """What :func:`step` returns (``World.step`` keeps the clearances, separations and velocities)."""

    clearance: np.ndarray  # (N, n) UAV–obstacle clearance
    separation: np.ndarray  # (N,) centre distance to the nearest UAV active before the step (inf: none)
    reached: np.ndarray  # (N,) bool
    obstacle_hit: np.ndarray  # (N,) obstacle id or −1
    uav_hit: np.ndarray  # (N,) UAV index or −1
    out_of_bounds: np.ndarray  # (N,) bool
    failed: np.ndarray  # (N,) bool
    ended: np.ndarray  # (N,) bool
    velocity: np.ndarray  # (N, 3) ground velocity


@njit
def maximum(a: float, b: float) -> float:
    """``np.maximum`` of two floats (nan wins)."""
    return a if (a >= b or a != a) else b


@njit
def minimum(a: float, b: float) -> float:
    """``np.minimum`` of two floats (nan wins)."""
    return a if (a <= b or a != a) else b


@njit
def _integrate_one(px, py, pz, speed, heading, gamma, v_cmd, omega, mu, max_acceleration, g_lo, g_hi, lateral,
                   wx, wy, wz, dt, bank, bank_rate):
    """One UAV of :func:`apf_marl.world.kinematics.integrate` (``max_acceleration < 0``,
    ``lateral < 0``, ``bank_rate < 0``: no limit), in its wind (wx, wy, wz), banked at ``bank``.
    Returns the new (x, y, z, speed, heading, gamma, bank)."""
    if max_acceleration < 0.0:
        v_new = v_cmd
        v_mean = v_cmd
    else:
        dv = minimum(maximum(v_cmd - speed, -max_acceleration * dt), max_acceleration * dt)
        v_new = speed + dv
        v_mean = speed + 0.5 * dv
    bank_new = bank
    if lateral >= 0.0:  # coordinated turn: |ω| ≤ g tan φ_max / v
        v_turn = maximum(v_mean, 1e-9)
        limit = lateral / v_turn
        omega = minimum(maximum(omega, -limit), limit)
        if bank_rate >= 0.0:  # the bank may change by bank_rate·dt: ω within g tan(φ_b ± rate dt) / v
            bank_max = math.atan2(lateral, GRAVITY)
            lo = maximum(bank - bank_rate * dt, -bank_max)
            hi = minimum(bank + bank_rate * dt, bank_max)
            omega = minimum(maximum(omega, GRAVITY * math.tan(lo) / v_turn), GRAVITY * math.tan(hi) / v_turn)
        bank_new = math.atan2(omega * v_turn, GRAVITY)
    gamma_new = minimum(maximum(gamma + mu * dt, g_lo), g_hi)
    mu_eff = (gamma_new - gamma) / dt
    c0 = c1 = s0 = s1 = s2 = 0.0
    for k in range(3):
        if k == 0:
            angle0, half = heading + gamma, omega + mu_eff
        elif k == 1:
            angle0, half = heading - gamma, omega - mu_eff
        else:
            angle0, half = gamma, mu_eff
        half = half * (0.5 * dt)
        if abs(half) < 1e-6:
            sinc = 1.0 - half * half / 6.0
        else:
            sinc = math.sin(half) / half
        mid = angle0 + half
        if k == 0:
            c0, s0 = sinc * math.cos(mid), sinc * math.sin(mid)
        elif k == 1:
            c1, s1 = sinc * math.cos(mid), sinc * math.sin(mid)
        else:
            s2 = sinc * math.sin(mid)
    scale = v_mean * dt
    x = px + (0.5 * scale * (c0 + c1) + wx * dt)
    y = py + (0.5 * scale * (s0 + s1) + wy * dt)
    z = pz + (scale * s2 + wz * dt)
    heading_new = wrap_angle_scalar(heading + omega * dt)
    return x, y, z, v_new, heading_new, gamma_new, bank_new


@njit
def integrate(position, speed, heading, gamma, command, max_acceleration, g_lo, g_hi, lateral, bank_rate, wind, dt,
              bank):
    """:func:`apf_marl.world.kinematics.integrate`, per UAV (``max_acceleration < 0``: none;
    ``wind (N, 3)``, a row per UAV)."""
    n = position.shape[0]
    pos = np.empty((n, 3))
    v_out = np.empty(n)
    h_out = np.empty(n)
    g_out = np.empty(n)
    b_out = np.empty(n)
    for i in range(n):
        pos[i, 0], pos[i, 1], pos[i, 2], v_out[i], h_out[i], g_out[i], b_out[i] = _integrate_one(
            position[i, 0], position[i, 1], position[i, 2], speed[i], heading[i], gamma[i],
            command[i, 0], command[i, 1], command[i, 2], max_acceleration, g_lo, g_hi, lateral, wind[i, 0],
            wind[i, 1], wind[i, 2], dt, bank[i], bank_rate)
    return pos, v_out, h_out, g_out, b_out


@njit
def fly(idx, action, position, speed, heading, gamma, command, message, low, high, max_acceleration, g_lo, g_hi,
        lateral, wind, dt, bank, bank_rate):
    """The kinematic part of :meth:`apf_marl.world.world.World.step` for the UAVs ``idx``, in place:
    ``kinematics.command_from_action``, ``integrate``, and the message clipped to [-1, 1].
    Returns the step's start and end positions ``(len(idx), 3)`` each."""
    k_rows = idx.shape[0]
    start = np.empty((k_rows, 3))
    end = np.empty((k_rows, 3))
    m = message.shape[1]
    for r in range(k_rows):
        i = idx[r]
        for k in range(3):
            start[r, k] = position[i, k]
            a = minimum(maximum(action[i, k], -1.0), 1.0)
            command[i, k] = low[k] + (a + 1.0) * (0.5 * (high[k] - low[k]))
        (position[i, 0], position[i, 1], position[i, 2], speed[i], heading[i], gamma[i], bank[i]) = _integrate_one(
            start[r, 0], start[r, 1], start[r, 2], speed[i], heading[i], gamma[i], command[i, 0], command[i, 1],
            command[i, 2], max_acceleration, g_lo, g_hi, lateral, wind[i, 0], wind[i, 1], wind[i, 2], dt, bank[i],
            bank_rate)
        for k in range(3):
            end[r, k] = position[i, k]
        for k in range(m):
            message[i, k] = minimum(maximum(action[i, 3 + k], -1.0), 1.0)
    return start, end


@njit
def ground_velocity(speed, heading, gamma, wind):
    """:meth:`apf_marl.world.world.World._ground_velocity`: airspeed along (φ, γ) plus each
    UAV's wind ``(N, 3)``."""
    n = speed.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        cg = math.cos(gamma[i])
        out[i, 0] = speed[i] * (cg * math.cos(heading[i])) + wind[i, 0]
        out[i, 1] = speed[i] * (cg * math.sin(heading[i])) + wind[i, 1]
        out[i, 2] = speed[i] * math.sin(gamma[i]) + wind[i, 2]
    return out


@njit
def cylinder_distance(rx, ry, rz, radius, half_height):
    """:func:`apf_marl.world.geometry.cylinder_distance_rel` of one offset."""
    radial = math.sqrt(rx * rx + ry * ry) - radius
    vertical = abs(rz) - half_height
    ro = maximum(radial, 0.0)
    vo = maximum(vertical, 0.0)
    return math.sqrt(ro * ro + vo * vo) + minimum(maximum(radial, vertical), 0.0)


@njit
def box_distance(rx, ry, rz, hx, hy, hz, cos_yaw, sin_yaw):
    """:func:`apf_marl.world.geometry.box_distance_rel` of one offset."""
    q0 = abs(cos_yaw * rx + sin_yaw * ry) - hx
    q1 = abs(cos_yaw * ry - sin_yaw * rx) - hy
    q2 = abs(rz) - hz
    m0, m1, m2 = maximum(q0, 0.0), maximum(q1, 0.0), maximum(q2, 0.0)
    outside = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2)
    return outside + minimum(maximum(maximum(q0, q1), q2), 0.0)


@njit(inline=True)
def _obstacle_distance(px, py, pz, o, g):
    """:meth:`apf_marl.world.obstacles.ObstacleField.pair_distance` of one point–obstacle pair
    (``g``: :class:`ObstacleGeometry`)."""
    center = g.center
    k = g.cyl_slot[o]
    if k >= 0:
        return cylinder_distance(px - center[o, 0], py - center[o, 1], pz - center[o, 2],
                                  g.cyl_radius[k], g.cyl_half_h[k])
    best = np.inf
    row = g.box_slot[o]
    offset, half = g.box_offset, g.box_half
    for j in range(g.box_gather.shape[1]):
        p = g.box_gather[row, j]
        if p < 0:
            continue
        d = box_distance(px - (center[o, 0] + offset[p, 0]), py - (center[o, 1] + offset[p, 1]),
                          pz - (center[o, 2] + offset[p, 2]), half[p, 0], half[p, 1], half[p, 2],
                          g.box_cos[p], g.box_sin[p])
        best = minimum(best, d)
    return best


@njit
def clearance_within(points, horizon, g):
    """:meth:`apf_marl.world.obstacles.ObstacleField.clearance_within` (``g``: :class:`ObstacleGeometry`)."""
    g = ObstacleGeometry(*g)  # named again: Python passes the plain tuple (see the module doc)
    center, bound_radius = g.center, g.bound_radius
    n_pts, n = points.shape[0], center.shape[0]
    out = np.empty((n_pts, n))
    for i in range(n_pts):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        for o in range(n):
            rx, ry, rz = px - center[o, 0], py - center[o, 1], pz - center[o, 2]
            bound = math.sqrt(rx * rx + ry * ry + rz * rz) - bound_radius[o]
            if bound <= horizon:
                bound = _obstacle_distance(px, py, pz, o, g)
            out[i, o] = bound
    return out


@njit
def swept_obstacles(a, b, length, end_clearance, shift, l_obs, moving, radius, g):
    """:meth:`apf_marl.world.world.World._swept_obstacles`: earliest sampled s with clearance
    below ``radius`` along each segment a → b, and the obstacle (lowest id on ties)."""
    k_rows, n = a.shape[0], g.center.shape[0]
    s_hit = np.full(k_rows, np.inf)
    obstacle = np.full(k_rows, -1)
    candidate = np.zeros((k_rows, n), dtype=np.bool_)
    reach = -np.inf
    found = False
    for u in range(k_rows):
        for o in range(n):
            if moving:
                near = end_clearance[u, o] - length[u] - l_obs[o] < radius
            else:
                near = end_clearance[u, o] - length[u] < radius
            if near:
                candidate[u, o] = True
                found = True
                reach = max(reach, length[u] + l_obs[o])
    if not found:
        return s_hit, obstacle
    n_samples = max(2, int(math.ceil(reach / (0.5 * radius))) + 1)
    step = 1.0 / (n_samples - 1)  # np.linspace(0, 1, n_samples)
    for u in range(k_rows):
        dx, dy, dz = b[u, 0] - a[u, 0], b[u, 1] - a[u, 1], b[u, 2] - a[u, 2]
        for o in range(n):
            if not candidate[u, o]:
                continue
            for j in range(n_samples):
                s = 1.0 if j == n_samples - 1 else j * step + 0.0
                t = 1.0 - s
                px = a[u, 0] + s * dx + t * shift[o, 0]
                py = a[u, 1] + s * dy + t * shift[o, 1]
                pz = a[u, 2] + s * dz + t * shift[o, 2]
                d = _obstacle_distance(px, py, pz, o, g)
                if d < radius:
                    if s < s_hit[u]:
                        s_hit[u] = s
                        obstacle[u] = o
                    break
    return s_hit, obstacle


@njit
def cylinder_closest(rx, ry, rz, radius, half_height):
    """:func:`apf_marl.world.geometry.cylinder_closest_rel` of one offset: (dist, qx, qy, qz)."""
    rho = math.sqrt(rx * rx + ry * ry)
    radial = rho - radius
    vertical = abs(rz) - half_height
    ro = maximum(radial, 0.0)
    vo = maximum(vertical, 0.0)
    dist = math.sqrt(ro * ro + vo * vo) + minimum(maximum(radial, vertical), 0.0)
    if rho > 0.0:
        ux, uy = rx / rho, ry / rho
    else:
        ux, uy = 1.0, 0.0
    inside = dist < 0.0
    to_side = inside and radial >= vertical
    rho_q = radius if to_side else minimum(rho, radius)
    if inside and not to_side:
        z_q = half_height if rz >= 0.0 else -half_height
    else:
        z_q = minimum(maximum(rz, -half_height), half_height)
    return dist, ux * rho_q, uy * rho_q, z_q


@njit
def box_closest(rx, ry, rz, hx, hy, hz, cos_yaw, sin_yaw):
    """:func:`apf_marl.world.geometry.box_closest_rel` of one offset: (dist, qx, qy, qz)."""
    lx = cos_yaw * rx + sin_yaw * ry
    ly = cos_yaw * ry - sin_yaw * rx
    lz = rz
    q0, q1, q2 = abs(lx) - hx, abs(ly) - hy, abs(lz) - hz
    m0, m1, m2 = maximum(q0, 0.0), maximum(q1, 0.0), maximum(q2, 0.0)
    q_max = maximum(maximum(q0, q1), q2)
    dist = math.sqrt(m0 * m0 + m1 * m1 + m2 * m2) + minimum(q_max, 0.0)
    if q_max < 0.0:  # inside: push the point onto the nearest face (first axis on ties)
        axis = 0
        if q1 > q0:
            axis = 1
        if q2 > max(q0, q1):
            axis = 2
        qx, qy, qz = lx, ly, lz
        if axis == 0:
            qx = hx if lx >= 0.0 else -hx
        elif axis == 1:
            qy = hy if ly >= 0.0 else -hy
        else:
            qz = hz if lz >= 0.0 else -hz
    else:
        qx = minimum(maximum(lx, -hx), hx)
        qy = minimum(maximum(ly, -hy), hy)
        qz = minimum(maximum(lz, -hz), hz)
    return dist, cos_yaw * qx - sin_yaw * qy, sin_yaw * qx + cos_yaw * qy, qz


@njit
def _before(a: float, ia: int, b: float, ib: int) -> bool:
    """Whether (a, ia) sorts before (b, ib): by value, nan last, ties by index."""
    if a != a:
        return b != b and ia < ib
    if b != b:
        return True
    return a < b or (a == b and ia < ib)


@njit
def _ahead(v: float, b: float) -> bool:
    """``_before(v, j, b, i)`` for an index j above i — as in :func:`smallest`, where columns
    arrive in index order: by value, nan last (an equal value stays behind).  Why ``smallest``
    does not call :func:`_insert_smallest`: without the index comparison it is 1.9× faster at
    30 columns and 2.6× at 100 (same results; measured against each other in one process)."""
    return v < b or (b != b and v == v)


@njit
def smallest(values, k):
    """:func:`apf_marl.world.link.smallest`: column indices of the k smallest entries of each row
    in stable-sort order, and which of them are finite."""
    rows, cols = values.shape
    kk = min(k, cols)
    chosen = np.zeros((rows, k), dtype=np.intp)
    ok = np.zeros((rows, k), dtype=np.bool_)
    best = np.empty(max(kk, 1))
    for i in range(rows):
        count = 0
        for j in range(cols):  # insertion into the sorted first kk (stable: ties keep index order)
            v = values[i, j]
            if count == kk and not _ahead(v, best[kk - 1]):
                continue
            pos = count if count < kk else kk - 1
            while pos > 0 and _ahead(v, best[pos - 1]):
                best[pos] = best[pos - 1]
                chosen[i, pos] = chosen[i, pos - 1]
                pos -= 1
            best[pos] = v
            chosen[i, pos] = j
            if count < kk:
                count += 1
        for s in range(kk):
            ok[i, s] = best[s] == best[s] and abs(best[s]) != np.inf
    return chosen, ok


@njit
def obstacle_block(clearance, sensing_range, descriptor, position, m):
    """The obstacle part of :meth:`apf_marl.environment.observation.ObservationLayout.encode`:
    the ``m`` nearest sensed obstacles' descriptors, centres relative to the UAV, ``(n, m, 16)``."""
    n, n_obs = clearance.shape
    sensed = np.empty((n, n_obs))
    for i in range(n):
        for o in range(n_obs):
            sensed[i, o] = clearance[i, o] if clearance[i, o] <= sensing_range else np.inf
    pick, ok = smallest(sensed, m)
    block = np.zeros((n, m, descriptor.shape[1]))
    for i in range(n):
        for s in range(m):
            if not ok[i, s]:
                continue
            o = pick[i, s]
            block[i, s, :] = descriptor[o, :]
            for k in range(3):
                block[i, s, OB_CENTER + k] -= position[i, k]
            block[i, s, OB_CLEARANCE] = clearance[i, o]
    return block


@njit
def bounds_and_obstacles(idx, a, b, clearance, shift, l_obs, moving, ctx, g):
    """The first part of :meth:`apf_marl.world.world.World._detect` for the rows ``idx``: step
    lengths, which steps end near their goal, and the first failure along each step — leaving
    the bounds or entering an obstacle — as ``(length, near, s_fail, hit_obstacle, out)``, the
    last three over all UAVs (``ctx``: :class:`StepContext`, ``g``: :class:`ObstacleGeometry`)."""
    goal, goal_radius, bounds_min, bounds_max = ctx.goal, ctx.goal_radius, ctx.bounds_min, ctx.bounds_max
    n_all = goal.shape[0]
    k_rows = idx.shape[0]
    s_fail = np.full(n_all, np.inf)
    hit_obs = np.full(n_all, -1)
    out = np.zeros(n_all, dtype=np.bool_)
    length = np.empty(k_rows)
    near = np.zeros(k_rows, dtype=np.bool_)
    for r in range(k_rows):
        i = idx[r]
        mx, my, mz = b[r, 0] - a[r, 0], b[r, 1] - a[r, 1], b[r, 2] - a[r, 2]
        length[r] = math.sqrt(mx * mx + my * my + mz * mz)
        gx, gy, gz = b[r, 0] - goal[i, 0], b[r, 1] - goal[i, 1], b[r, 2] - goal[i, 2]
        # relative to the goal, which moved by goal_shift over the step
        rx, ry, rz = mx - ctx.goal_shift[i, 0], my - ctx.goal_shift[i, 1], mz - ctx.goal_shift[i, 2]
        near[r] = math.sqrt(gx * gx + gy * gy + gz * gz) - math.sqrt(rx * rx + ry * ry + rz * rz) <= goal_radius
        outside = False
        s = np.inf
        for k in range(3):  # World._exit_parameter
            d = b[r, k] - a[r, k]
            if b[r, k] > bounds_max[k]:
                outside = True
                s = min(s, (bounds_max[k] - a[r, k]) / d)
            if b[r, k] < bounds_min[k]:
                outside = True
                s = min(s, (bounds_min[k] - a[r, k]) / d)
        if outside:
            s_fail[i] = minimum(maximum(s, 0.0), 1.0)
            out[i] = True
    if g.center.shape[0]:
        end = np.empty((k_rows, g.center.shape[0]))
        for r in range(k_rows):
            end[r, :] = clearance[idx[r], :]
        s_obs, which = swept_obstacles(a, b, length, end, shift, l_obs, moving, ctx.radius, g)
        for r in range(k_rows):
            i = idx[r]
            if s_obs[r] < s_fail[i]:
                s_fail[i], hit_obs[i], out[i] = s_obs[r], which[r], False
    return length, near, s_fail, hit_obs, out


@njit
def pairwise_distance(position):
    """:meth:`apf_marl.world.world.World.pairwise_distance` (n > 1): ``(n, n)``, inf on the diagonal."""
    n = position.shape[0]
    out = np.empty((n, n))
    for i in range(n):
        out[i, i] = np.inf
        for j in range(i + 1, n):  # p_j − p_i is exactly −(p_i − p_j): the same squares
            out[i, j] = out[j, i] = centre_distance(position, i, j)
    return out


@njit
def first_entry(rx, ry, rz, wx, wy, wz, radius):
    """:func:`apf_marl.world.world.first_entry` of one relative path."""
    a = 0.0 + wx * wx + wy * wy + wz * wz
    b = 2.0 * (0.0 + rx * wx + ry * wy + rz * wz)
    c = (0.0 + rx * rx + ry * ry + rz * rz) - radius * radius
    if c <= 0.0:
        return 0.0
    disc = b * b - 4.0 * a * c
    s = (-b - math.sqrt(maximum(disc, 0.0))) / (2.0 * a) if a != 0.0 else np.nan
    if disc >= 0.0 and a > 0.0 and s >= 0.0 and s <= 1.0:
        return s
    return np.inf


@njit
def swept_uavs(idx, position, a, move, length, reach):
    """:meth:`apf_marl.world.world.World._swept_uavs`: per active UAV the earliest s of a UAV–UAV
    contact and the UAV hit.  Pairs run in the reference's order (row-major ``nonzero``); an
    equal s later in that order wins, as in its descending-s loop.  ``position``: every UAV's
    position after the step (the end distances of the broad phase); the candidate pairs come from
    an all-pairs loop below :data:`GRID_MIN_UAVS` UAVs, from :func:`apf_marl.world.grid.close_pairs`
    from there on (the same pairs, in the same order)."""
    m = idx.shape[0]
    s_hit = np.full(m, np.inf)
    other = np.full(m, -1, dtype=np.int64)
    broad = reach + 2.0 * np.max(length)
    if position.shape[0] < GRID_MIN_UAVS:
        pairs, ends = _all_close_pairs(position, idx, broad)
    else:
        pairs, ends = close_pairs(position, idx, broad)
    for p in range(pairs.shape[0]):
        i, j, end = pairs[p, 0], pairs[p, 1], ends[p]
        if not end < reach + length[i] + length[j]:
            continue
        s = first_entry(a[j, 0] - a[i, 0], a[j, 1] - a[i, 1], a[j, 2] - a[i, 2], move[j, 0] - move[i, 0],
                        move[j, 1] - move[i, 1], move[j, 2] - move[i, 2], reach)
        if not np.isfinite(s):
            continue
        if s <= s_hit[i]:
            s_hit[i], other[i] = s, idx[j]
        if s <= s_hit[j]:
            s_hit[j], other[j] = s, idx[i]
    return s_hit, other


@njit
def _all_close_pairs(position, idx, radius):
    """:func:`apf_marl.world.grid.close_pairs` by an all-pairs loop."""
    m = idx.shape[0]
    pairs = np.empty((m * (m - 1) // 2, 2), dtype=np.int64)
    ends = np.empty(m * (m - 1) // 2)
    p = 0
    for r in range(m):
        for q in range(r + 1, m):
            end = centre_distance(position, idx[r], idx[q])
            if end < radius:
                pairs[p, 0], pairs[p, 1], ends[p] = r, q, end
                p += 1
    return pairs[:p], ends[:p]


@njit
def separation(position, idx):
    """Each UAV's centre distance to the nearest other UAV of ``idx`` (ascending indices; inf if
    none): the row minima of :func:`pairwise_distance` over those columns.  An all-pairs loop below
    :data:`GRID_MIN_UAVS` UAVs, :func:`apf_marl.world.grid.nearest_distance` from there on."""
    n = position.shape[0]
    if n >= GRID_MIN_UAVS:
        use = np.zeros(n, dtype=np.bool_)
        for r in range(idx.shape[0]):
            use[idx[r]] = True
        return nearest_distance(position, use)
    out = np.full(n, np.inf)
    for i in range(n):
        for r in range(idx.shape[0]):
            j = idx[r]
            if j != i:
                out[i] = minimum(out[i], centre_distance(position, min(i, j), max(i, j)))
    return out


NO_PACKET = np.iinfo(np.int64).min // 2
"""``DataLink``'s "never received" send step."""

GRID_MIN_UAVS = 128
"""From this many UAVs on, the UAV–UAV queries walk a grid (:mod:`apf_marl.world.grid`) instead
of looping over all pairs; both give the same bits (``tests/test_grid.py``)."""


@njit
def neighbor_block(ring, pair_step, live_until, latest, history, now_step, max_age_steps, dt, positions, k):
    """The neighbor slots of :meth:`ObservationLayout.encode`: ``(n, k, payload + 2)`` —
    the k nearest valid senders by last received position (``DataLink.nearest``), their payload
    with the position made relative, the packet's age and 1 (valid); invalid slots all zeros.
    ``pair_step``, ``live_until``: ``DataLink``'s (:func:`last_packet`).  An all-pairs loop below
    :data:`GRID_MIN_UAVS` UAVs, a grid walk from there on."""
    if positions.shape[0] < GRID_MIN_UAVS:
        return neighbor_block_dense(ring, pair_step, live_until, latest, history, now_step, max_age_steps, dt,
                                    positions, k)
    return neighbor_block_grid(ring, pair_step, live_until, latest, history, now_step, max_age_steps, dt,
                               positions, k)


@njit(inline="always")
def last_packet(pair_step, live_until, latest, r, c):
    """:attr:`apf_marl.world.link.DataLink.last_step` ``[r, c]``: stored per pair, or for a
    uniform link (``pair_step`` empty) the latest delivered step in which both were live."""
    if pair_step.shape[0]:
        return pair_step[r, c]
    if r == c:
        return NO_PACKET
    return min(latest, live_until[r], live_until[c])


@njit
def neighbor_block_dense(ring, pair_step, live_until, latest, history, now_step, max_age_steps, dt, positions, k):
    """:func:`neighbor_block` by an all-pairs loop (the reference of the grid's walk)."""
    n, payload = positions.shape[0], ring.shape[2]
    d2 = np.empty((n, n))
    g_latest = latest % history  # most entries hold the latest generation
    for r in range(n):
        for c in range(n):
            sent = last_packet(pair_step, live_until, latest, r, c)
            if now_step - sent > max_age_steps:
                d2[r, c] = np.inf
                continue
            g = g_latest if sent == latest else sent % history
            dx = ring[g, c, 0] - positions[r, 0]
            dy = ring[g, c, 1] - positions[r, 1]
            dz = ring[g, c, 2] - positions[r, 2]
            d2[r, c] = dx * dx + dy * dy + dz * dz
    pick, ok = smallest(d2, k)
    block = np.zeros((n, k, payload + 2))
    for r in range(n):
        for s in range(k):
            if not ok[r, s]:
                continue
            c = pick[r, s]
            sent = last_packet(pair_step, live_until, latest, r, c)
            g = sent % history
            for f in range(payload):  # the packet [position, velocity, message] fills the slot's head
                relative = NB_POSITION <= f < NB_POSITION + 3
                block[r, s, f] = ring[g, c, f] - positions[r, f - NB_POSITION] if relative else ring[g, c, f]
            block[r, s, payload] = (now_step - sent) * dt  # age
            block[r, s, payload + 1] = 1.0  # valid
    return block


@njit
def _insert_smallest(best_v, best_c, count, v, c):
    """Insert (v, c) into the ascending first ``count`` of ``best_v``/``best_c`` (by value, ties
    by index: :func:`_before`), keeping at most their length; returns the new count."""
    k = best_v.shape[0]
    if count == k and not _before(v, c, best_v[k - 1], best_c[k - 1]):
        return count
    pos = count if count < k else k - 1
    while pos > 0 and _before(v, c, best_v[pos - 1], best_c[pos - 1]):
        best_v[pos] = best_v[pos - 1]
        best_c[pos] = best_c[pos - 1]
        pos -= 1
    best_v[pos] = v
    best_c[pos] = c
    return min(count + 1, k)


@njit
def neighbor_block_grid(ring, pair_step, live_until, latest, history, now_step, max_age_steps, dt, positions, k):
    """:func:`neighbor_block` by a grid walk, bit for bit the all-pairs result.

    The senders are binned by their latest packet's horizontal position q; every packet a
    receiver may hold from a sender lies within E of q, E the sender's largest horizontal
    displacement since the oldest packet that receiver holds.  A receiver walks the rings of
    cells around it until it has found all the senders it hears, or k of them nearer than any
    sender beyond the rings can be (ring bound − E)."""
    n, payload = positions.shape[0], ring.shape[2]
    block = np.zeros((n, k, payload + 2))
    if k == 0 or now_step - latest > max_age_steps:
        return block  # no packet still valid
    g_latest = latest % history
    heard, oldest = _heard(pair_step, live_until, latest, now_step, max_age_steps, n)
    first = latest
    for r in range(n):
        if heard[r] and oldest[r] < first:
            first = oldest[r]
    # drift[t]: the largest horizontal displacement of any sender from generation first + t to
    # the latest one (over the generations from first + t on)
    span = latest - first + 1
    drift = np.zeros(span + 1)
    for t in range(span - 1, -1, -1):
        g = (first + t) % history
        worst = 0.0
        for c in range(n):
            dx = ring[g, c, 0] - ring[g_latest, c, 0]
            dy = ring[g, c, 1] - ring[g_latest, c, 1]
            worst = max(worst, math.sqrt(dx * dx + dy * dy))
        drift[t] = max(worst, drift[t + 1])
    every = np.ones(n, dtype=np.bool_)
    grid = CellGrid(*build_grid(ring[g_latest, :, 0].copy(), ring[g_latest, :, 1].copy(), every, 1.0))
    best_v = np.empty(k)
    best_c = np.empty(k, dtype=np.int64)
    for r in range(n):
        if heard[r] == 0:
            continue
        reach_in = drift[oldest[r] - first]
        ix, iy = cell_of(grid, positions[r, 0], positions[r, 1])
        rho = first_ring(grid, ix, iy)
        count = seen = 0
        while True:
            for cell in ring_cells(grid, ix, iy, rho):
                for t in range(grid.start[cell], grid.start[cell + 1]):
                    c = grid.order[t]
                    sent = last_packet(pair_step, live_until, latest, r, c)
                    if now_step - sent > max_age_steps:
                        continue
                    seen += 1
                    g = g_latest if sent == latest else sent % history
                    dx = ring[g, c, 0] - positions[r, 0]
                    dy = ring[g, c, 1] - positions[r, 1]
                    dz = ring[g, c, 2] - positions[r, 2]
                    d2 = dx * dx + dy * dy + dz * dz
                    if d2 == d2 and d2 != np.inf:
                        count = _insert_smallest(best_v, best_c, count, d2, c)
            if seen == heard[r] or ring_covers(grid, ix, iy, rho):
                break
            beyond = ring_bound(grid, rho) - reach_in
            if count == k and beyond > 0.0 and best_v[k - 1] < beyond * beyond:
                break
            rho += 1
        for s in range(count):
            c = best_c[s]
            sent = last_packet(pair_step, live_until, latest, r, c)
            g = sent % history
            for f in range(payload):  # as neighbor_block_dense fills a slot
                relative = NB_POSITION <= f < NB_POSITION + 3
                block[r, s, f] = ring[g, c, f] - positions[r, f - NB_POSITION] if relative else ring[g, c, f]
            block[r, s, payload] = (now_step - sent) * dt  # age
            block[r, s, payload + 1] = 1.0  # valid
    return block


@njit
def _heard(pair_step, live_until, latest, now_step, max_age_steps, n):
    """Per receiver: how many senders it holds a valid packet from, and a send step no later
    than the oldest of them (for a uniform link the oldest live sender's, over all receivers)."""
    heard = np.zeros(n, dtype=np.int64)
    oldest = np.full(n, latest)
    if pair_step.shape[0]:
        for r in range(n):
            for c in range(n):
                sent = pair_step[r, c]
                if now_step - sent <= max_age_steps:
                    heard[r] += 1
                    oldest[r] = min(oldest[r], sent)
        return heard, oldest
    valid_from = now_step - max_age_steps  # a packet sent at or after this step is valid
    if latest < valid_from:
        return heard, oldest
    live, first = 0, latest
    for c in range(n):
        if live_until[c] >= valid_from:
            live += 1
            first = min(first, live_until[c])
    for r in range(n):
        if live_until[r] >= valid_from:
            heard[r] = live - 1
            oldest[r] = first
    return heard, oldest


@njit
def events(idx, a, b, clearance, shift, l_obs, moving, position, ctx, g):
    """:meth:`apf_marl.world.world.World._detect` whole: ``(reached, obstacle_hit, uav_hit,
    out_of_bounds)`` over all UAVs, from :func:`bounds_and_obstacles`, the goal entry
    (:func:`first_entry`) and :func:`swept_uavs` (``position``: every UAV's, after the step),
    combined as the reference does."""
    ctx, g = StepContext(*ctx), ObstacleGeometry(*g)  # named again: Python passes plain tuples
    goal, goal_radius = ctx.goal, ctx.goal_radius
    n = goal.shape[0]
    length, near, s_fail, hit_obs, out = bounds_and_obstacles(idx, a, b, clearance, shift, l_obs, moving, ctx, g)
    s_goal = np.full(n, np.inf)
    hit_uav = np.full(n, -1)
    move = b - a
    for r in range(idx.shape[0]):
        if near[r]:
            i = idx[r]
            gs = ctx.goal_shift
            s_goal[i] = first_entry(a[r, 0] - goal[i, 0] + gs[i, 0], a[r, 1] - goal[i, 1] + gs[i, 1],
                                    a[r, 2] - goal[i, 2] + gs[i, 2], move[r, 0] - gs[i, 0], move[r, 1] - gs[i, 1],
                                    move[r, 2] - gs[i, 2], goal_radius)
    if idx.shape[0] > 1:
        s_uav, other = swept_uavs(idx, position, a, move, length, 2.0 * ctx.radius)
        for r in range(idx.shape[0]):
            i = idx[r]
            if s_uav[r] < s_fail[i]:
                s_fail[i], hit_uav[i], out[i], hit_obs[i] = s_uav[r], other[r], False, -1
    reached = np.zeros(n, dtype=np.bool_)
    obstacle_hit = np.full(n, -1)
    uav_hit = np.full(n, -1)
    out_of_bounds = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        reached[i] = np.isfinite(s_goal[i]) and s_goal[i] < s_fail[i]
        if np.isfinite(s_fail[i]) and not reached[i]:
            obstacle_hit[i], uav_hit[i], out_of_bounds[i] = hit_obs[i], hit_uav[i], out[i]
    return reached, obstacle_hit, uav_hit, out_of_bounds


@njit
def advance(center, velocity, half_extent, descriptor, dt, bounds_min, bounds_max):
    """:meth:`apf_marl.world.obstacles.ObstacleField.advance` (moving fields), in place."""
    for o in range(center.shape[0]):
        for k in range(3):
            c = center[o, k] + velocity[o, k] * dt
            lo, hi = bounds_min[k] + half_extent[o, k], bounds_max[k] - half_extent[o, k]
            fits = lo <= hi  # an obstacle wider than the field along k does not reflect along k
            below, above = fits and c < lo, fits and c > hi
            if below:
                c = 2 * lo - c
            if above:
                c = 2 * hi - c
            center[o, k] = c
            if below or above:
                velocity[o, k] = -velocity[o, k]
            descriptor[o, OB_CENTER + k] = center[o, k]
            descriptor[o, OB_VELOCITY + k] = velocity[o, k]


@njit
def step(idx, action, uav, limits, motion, ctx, g):
    """:meth:`apf_marl.world.world.World.step` up to the broadcast, in place (``uav``:
    :class:`UavState`, the obstacle centres in ``g`` and ``motion``'s velocities and descriptor):
    :func:`fly`, :func:`advance`, :func:`clearance_within`, :func:`separation`,
    :func:`events` and :func:`ground_velocity`.  Returns the fields of a :class:`StepResult`, in
    its order, as a plain tuple: numba boxes a returned named tuple through pickle (~4 µs a
    step), so the caller names them (``StepResult._make``)."""
    # named again: Python passes plain tuples (see the module doc)
    uav, limits, motion = UavState(*uav), FlightLimits(*limits), ObstacleMotion(*motion)
    ctx, g = StepContext(*ctx), ObstacleGeometry(*g)
    a, b = fly(idx, action, uav.position, uav.speed, uav.heading, uav.gamma, uav.command, uav.message, limits.low,
               limits.high, limits.max_acceleration, limits.gamma_min, limits.gamma_max,
               limits.max_lateral_acceleration, ctx.wind, ctx.dt, uav.bank, limits.max_bank_rate)
    center = g.center
    n_obs = center.shape[0]
    shift = np.zeros((n_obs, 3))
    l_obs = np.zeros(n_obs)
    if motion.moving:
        start = center.copy()
        advance(center, motion.velocity, motion.half_extent, motion.descriptor, ctx.dt, ctx.bounds_min,
                ctx.bounds_max)
        for o in range(n_obs):  # World._obstacle_shift
            for k in range(3):
                shift[o, k] = center[o, k] - start[o, k]
            l_obs[o] = math.sqrt(shift[o, 0] * shift[o, 0] + shift[o, 1] * shift[o, 1] + shift[o, 2] * shift[o, 2])
    clearance = clearance_within(uav.position, ctx.clearance_horizon, g)
    nearest = separation(uav.position, idx)
    reached, obstacle_hit, uav_hit, out_of_bounds = events(idx, a, b, clearance, shift, l_obs, motion.moving,
                                                           uav.position, ctx, g)
    failed = np.empty(reached.shape[0], dtype=np.bool_)
    ended = np.empty(reached.shape[0], dtype=np.bool_)
    for i in range(reached.shape[0]):  # StepEvents.failed and .ended
        failed[i] = obstacle_hit[i] >= 0 or uav_hit[i] >= 0 or out_of_bounds[i]
        ended[i] = reached[i] or failed[i]
    for r in range(idx.shape[0]):
        if ended[idx[r]]:
            uav.active[idx[r]] = False
    return (clearance, nearest, reached, obstacle_hit, uav_hit, out_of_bounds, failed, ended,
            ground_velocity(uav.speed, uav.heading, uav.gamma, ctx.wind))


@njit
def queue_packets(pending_mask, pending_step, counters, mask, attempted, step, drop, draw):
    """:meth:`apf_marl.world.link.DataLink._send` once its pending ring has room: the ``attempted``
    packets of ``mask`` counted, those whose ``draw (n, n)`` (float32, unread when ``drop`` is 0)
    is below ``drop`` lost — compared in float32, as numpy compares the float32 draw with ``drop``
    — and the rest queued as step ``step``'s (``counters``: latest, sent, lost, head, length)."""
    counters[1] += attempted
    if drop > 0.0:
        threshold = np.float32(drop)
        n = mask.shape[0]
        kept = 0
        for r in range(n):
            for c in range(n):
                mask[r, c] = mask[r, c] and draw[r, c] >= threshold
                kept += mask[r, c]
        counters[2] += attempted - kept
    size = pending_step.shape[0]
    tail = (counters[3] + counters[4]) % size
    pending_mask[tail] = mask
    pending_step[tail] = step
    counters[4] += 1


@njit
def deliver_packets(pending_mask, pending_step, counters, last_step, delay_steps, now_step):
    """:meth:`apf_marl.world.link.DataLink.deliver`: every queued packet whose latency has elapsed
    by ``now_step`` becomes its receivers' last packet from its sender."""
    size = pending_step.shape[0]
    n = last_step.shape[0]
    while counters[4] > 0 and pending_step[counters[3]] + delay_steps <= now_step:
        head = counters[3]
        sent_step = pending_step[head]
        for r in range(n):
            for c in range(n):
                if pending_mask[head, r, c]:
                    last_step[r, c] = sent_step
        counters[0] = sent_step
        counters[3] = (head + 1) % size
        counters[4] -= 1


@njit
def _write_payloads(ring, slot, position, velocity, message):
    """Every UAV's packet [position, velocity, message] into ring row ``slot``."""
    for i in range(position.shape[0]):
        for k in range(3):
            ring[slot, i, k] = position[i, k]
            ring[slot, i, 3 + k] = velocity[i, k]
        for k in range(message.shape[1]):
            ring[slot, i, 6 + k] = message[i, k]


@njit
def broadcast_live(ring, slot, position, velocity, message, senders, live_until, sending, step):
    """A uniform link's broadcast (``DataLink._send_live``): the payloads into ring row ``slot``
    and, unless a sender did not send last time (``(True, 0)``: nothing else done), the live
    senders noted and the packets counted: ``(False, attempted)``."""
    n = position.shape[0]
    _write_payloads(ring, slot, position, velocity, message)
    for i in range(n):
        if senders[i] and not sending[i]:
            return True, 0
    live = 0
    for i in range(n):
        if senders[i]:
            live_until[i] = step
            live += 1
        sending[i] = senders[i]
    return False, live * (live - 1)


@njit
def broadcast_mask(ring, slot, position, velocity, message, senders):
    """:meth:`apf_marl.world.link.DataLink.broadcast` without a range limit, before loss: the
    senders' payloads (position, velocity, message) into ring row ``slot``, and the
    ``(receiver, sender)`` mask of live pairs with its count."""
    n = position.shape[0]
    _write_payloads(ring, slot, position, velocity, message)
    mask = np.empty((n, n), dtype=np.bool_)
    count = 0
    for r in range(n):
        for c in range(n):
            live = senders[r] and senders[c] and r != c
            mask[r, c] = live
            count += live
    return mask, count
