"""A-APF and B-APF: the comparators of seed 000 §3.5 — **our re-implementations**.

Seed 000 compares against "A-APF (using symmetric virtual targets)" and "B-APF (using hexagonal
guidance)" without describing them further, and their originals could not be read.  Both are
implemented here to the specification in docs/controllers/escape_apf.md, and every table that
shows them marks them as re-implementations.

Shared machinery (``TrapEscapeApf``): a base potential field, the local-minimum test — goal not
reached and either ‖F_total‖ < ε_F or the UAV moved less than δ over the last N steps — and
waypoint following: while escaping, the current waypoint replaces the goal in the attraction
(repulsion kept).  The variants differ only in the base field and in the waypoints they plan.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from apf_marl.controllers import forces
from apf_marl.controllers.base import Controller
from apf_marl.controllers.params import ApfParams
from apf_marl.controllers.perception import Perception
from apf_marl.controllers.t_apf import khatib_field

__all__ = ["AApf", "BApf", "EscapeParams"]


@dataclass(frozen=True)
class EscapeParams(ApfParams):
    """Seed 000 §3 values plus the trap-escape settings (ours; configs/apf_seed000.yaml)."""

    stall_force: float
    stall_window: float
    stall_distance: float
    escape_distance: float
    waypoint_reach: float
    release_clearance: float
    goal_exponent: float
    waypoint_bounds_check: float = 1.0


class TrapEscapeApf(Controller):
    """A base field plus local-minimum detection and waypoint-guided escape."""

    Params = EscapeParams

    def base_forces(self, p: Perception, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(attraction to ``target``, total repulsion) of the variant's base field."""
        raise NotImplementedError

    def plan(self, p: Perception, i: int, f_rep: np.ndarray, mem: dict) -> list[np.ndarray]:
        """Absolute waypoints that lead agent ``i`` out of its trap (``mem``: its memory)."""
        raise NotImplementedError

    def _segment_clear(self, p: Perception, i: int, target_rel: np.ndarray) -> bool:
        frac = np.linspace(0.05, 1.0, 20)
        pts = np.zeros((p.position.shape[0], frac.size, 3))
        pts[i] = frac[:, None] * target_rel
        d = p.obstacles.distance(pts)[i]
        return bool(np.all(d >= self.params.release_clearance))

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        c = self.params
        p = Perception.from_batch(observations, self.layout, compensate=True)
        n = observations.shape[0]
        window = max(2, int(round(c.stall_window / self.dt)))
        f_att, f_rep = self.base_forces(p, p.goal)
        total = f_att + f_rep
        mag = np.sqrt((total * total).sum(axis=1))
        target = p.goal.copy()
        for i, a in enumerate(agents):
            mem = self.memory.setdefault(a, {"history": [], "waypoints": []})
            hist = mem["history"]
            hist.append(p.position[i].copy())
            del hist[:-window]
            wps = mem["waypoints"]
            blocked = not self._segment_clear(p, i, p.goal[i])
            if wps and not blocked and not mem.get("stall_plan"):
                wps.clear()  # the way to the goal is open: leave the escape
            reached = False
            while wps and np.linalg.norm(wps[0] - p.position[i]) <= c.waypoint_reach:
                wps.pop(0)
                reached = True
            moved = np.linalg.norm(hist[-1] - hist[0]) if len(hist) == window else np.inf
            stuck = mag[i] < c.stall_force or moved < c.stall_distance
            if stuck and wps:
                wps.pop(0)  # stalled short of this waypoint: it is out of reach, skip it
            if stuck and not wps:
                # a local minimum: plan an escape even if the straight way looks open (the
                # balance of attraction and repulsion, not a wall, may be what holds the UAV)
                wps.extend(self.plan(p, i, f_rep[i], mem))
                mem["stall_plan"] = not blocked
            elif reached and not wps and blocked:
                wps.extend(self.plan(p, i, f_rep[i], mem))  # keep walking round the obstacle
                mem["stall_plan"] = False
            if stuck:
                mem["history"] = hist[-1:]
            if wps:
                target[i] = wps[0] - p.position[i]
        f_att, f_rep = self.base_forces(p, target)
        turn = np.array([self.memory[a].get("turn", 0.0) if c.turn_memory else 0.0 for a in agents])
        out = np.zeros((n, self.action_size), dtype=np.float32)
        out[:, :3] = forces.force_to_action(
            f_att + f_rep, p.heading, p.gamma, self.low, self.high, self.gamma_bounds, self.response_time,
            c.force_saturation, turn, p.speed, self.speed_gain,
        )
        for a, side in zip(agents, turn.tolist()):
            self.memory[a]["turn"] = side
        return out

    def _field_box(self) -> tuple[np.ndarray, np.ndarray]:
        """The field's bounds shrunk by L_safe: where escape waypoints may lie."""
        margin = self.params.safe_distance
        return (np.asarray(self.scenario.bounds.min, float) + margin,
                np.asarray(self.scenario.bounds.max, float) - margin)

    def _inside_field(self, points: np.ndarray) -> np.ndarray:
        """Whether absolute points ``(P, 3)`` lie at least L_safe inside the field's bounds."""
        lo, hi = self._field_box()
        return ((points >= lo) & (points <= hi)).all(axis=-1)

    def _into_field(self, points: np.ndarray) -> np.ndarray:
        """Absolute points moved L_safe inside the field's bounds (``waypoint_bounds_check``)."""
        return np.clip(points, *self._field_box())

    # -- shared helpers -------------------------------------------------------------------------
    def _reachable(self, p: Perception, i: int, rel_points: np.ndarray) -> np.ndarray:
        """Whether the straight segment from agent ``i`` to each relative point keeps 2 L_safe clearance."""
        frac = np.linspace(0.05, 1.0, 20)
        pts = np.zeros((p.position.shape[0], rel_points.shape[0] * frac.size, 3))
        pts[i] = (rel_points[:, None, :] * frac[None, :, None]).reshape(-1, 3)
        d = p.obstacles.distance(pts)[i].min(axis=-1).reshape(rel_points.shape[0], frac.size)
        return d.min(axis=1) >= 2.0 * self.params.safe_distance

    def _horizontal_basis(self, p: Perception, i: int) -> tuple[np.ndarray, np.ndarray]:
        g = p.goal[i].copy()
        g[2] = 0.0
        e1 = g / max(np.linalg.norm(g), 1e-9)
        e2 = np.array([-e1[1], e1[0], 0.0])
        return e1, e2


class AApf(TrapEscapeApf):
    """A-APF, symmetric virtual targets — **our re-implementation** (see module doc).

    Base field: T-APF (Khatib).  On a local minimum, two candidates V± = p ± d n̂ with n̂ ⊥ the
    goal direction (horizontal) are mirror images about the UAV–goal line; the one with fewer
    obstacles within ρ0 (ties: lower repulsive potential, i.e. larger clearance) is taken.
    """

    name = "a_apf"

    def base_forces(self, p: Perception, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        c = self.params
        return forces.attraction(target, c.k_att, c.length_scale), khatib_field(p, c)

    def plan(self, p: Perception, i: int, f_rep: np.ndarray, mem: dict) -> list[np.ndarray]:
        c = self.params
        e1, e2 = self._horizontal_basis(p, i)
        # Mirror pairs about the UAV–goal line: ±90° first (V± = p ± d n̂), then ±135°, 180°
        # (ours: when both perpendicular targets are walled off, as inside a U, back out).
        order = []
        for ang in (np.pi / 2, 3 * np.pi / 4, np.pi):
            left, right = np.cos(ang) * e1 + np.sin(ang) * e2, np.cos(ang) * e1 - np.sin(ang) * e2
            pair = np.stack([left, right]) * c.escape_distance
            pts = np.zeros((p.position.shape[0], 2, 3))
            pts[i] = pair
            d = p.obstacles.distance(pts)[i]  # (2, M)
            crowd = (d <= c.influence_obstacle).sum(axis=1)
            nearest = np.min(d, axis=1, initial=np.inf)
            rank = list(np.lexsort((-nearest, crowd)))
            if "side" in mem:  # keep walking round the same side once a side was chosen
                rank = [0, 1] if mem["side"] > 0 else [1, 0]
            order += [pair[k] for k in rank]
        order = np.array(order)
        ok = self._reachable(p, i, order)
        if c.waypoint_bounds_check:  # generic (ours): no escape target outside the field
            inside = self._inside_field(p.position[i] + order)
            order, ok = (order[inside], ok[inside]) if inside.any() else (order, ok)
        chosen = order[ok] if ok.any() else order
        mem["side"] = 1.0 if float(chosen[0] @ e2) >= 0.0 else -1.0
        return [p.position[i] + v for v in chosen[:1]]


class BApf(TrapEscapeApf):
    """B-APF, hexagonal guidance after Fan et al. (2020) — **our re-implementation**.

    Base field: goal-distance-weighted repulsion (Ge & Cui 2000, n ≥ 1, always on).  On a local
    minimum, a regular hexagon V_k = c + R[cos θ_k e1 + sin θ_k e2] (e2 ⊥ e1 horizontal),
    centred (ours) on the trapping obstacle, the nearest one, with R = its bounding radius plus a
    margin; e1 points from the centre toward the goal.  Starting at the vertex 60° round from
    the UAV, the vertices are followed toward the goal side (θ → 0).  A vertex the UAV stalls
    short of is skipped; each new hexagon of the episode is 1.5 times larger; the escape ends
    when the segment to the goal is clear.
    """

    name = "b_apf"

    def base_forces(self, p: Perception, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        c = self.params
        scale = c.length_scale
        t_dist = np.sqrt((target * target).sum(axis=1))
        u_t = target / np.maximum(t_dist, 1e-12)[:, None]
        clearance, closest = p.obstacles.closest()
        away, _ = forces.unit(-closest)
        f1, f2 = forces.goal_weighted_repulsion(
            away, clearance, u_t[:, None], t_dist[:, None], c.k_rep, c.influence_obstacle, c.goal_exponent, scale
        )
        f = f1.sum(axis=1) + f2.sum(axis=1)
        if p.nb_position.shape[1]:
            away_nb, dist_nb = forces.unit(-p.nb_position)
            dist_nb = np.where(p.nb_valid, dist_nb, np.inf)
            g1, g2 = forces.goal_weighted_repulsion(
                away_nb, dist_nb, u_t[:, None], t_dist[:, None], c.k_rep, c.influence_uav, c.goal_exponent, scale
            )
            f = f + g1.sum(axis=1) + g2.sum(axis=1)
        return forces.attraction(target, c.k_att, scale), f

    def plan(self, p: Perception, i: int, f_rep: np.ndarray, mem: dict) -> list[np.ndarray]:
        c = self.params
        g = p.obstacles
        if not g.any:
            return []  # nothing sensed to walk round
        clearance, _ = g.closest()
        k = int(np.argmin(clearance[i]))
        centre = g.center[i, k].copy()
        centre[2] = 0.0
        laps = mem.get("laps", 0)
        mem["laps"] = laps + 1
        # a numerical guard (ours): the radius stops growing at 1e100 m, reached only after
        # ~560 replans; unguarded, one Monte Carlo field overflowed to inf and emitted NaN
        radius = min((g.bounding_radius()[i, k] + c.escape_distance) * (1.5 ** min(laps, 600)), 1e100)
        to_goal = p.goal[i] - centre
        to_goal[2] = 0.0
        e1 = to_goal / max(np.linalg.norm(to_goal), 1e-9)
        e2 = np.array([-e1[1], e1[0], 0.0])
        me = -centre
        theta_u = math.atan2(float(me @ e2), float(me @ e1))  # where the UAV stands round the obstacle
        side = 1.0 if float(f_rep @ e2) <= 0.0 else -1.0
        # walk round toward the goal side (θ → 0), one vertex every 60°, starting next to the UAV
        step = -np.sign(theta_u) * np.pi / 3 if abs(theta_u) > 1e-6 else side * np.pi / 3
        n_steps = max(1, int(np.ceil(abs(theta_u) / (np.pi / 3))))
        ang = theta_u + step * np.arange(1, n_steps + 1)
        verts = centre + radius * (np.cos(ang)[:, None] * e1 + np.sin(ang)[:, None] * e2)
        verts[:, 2] = 0.0
        waypoints = p.position[i] + verts
        if c.waypoint_bounds_check:  # generic (ours): vertices beyond the field are moved inside it
            waypoints = self._into_field(waypoints)
        return list(waypoints)

