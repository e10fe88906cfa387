"""Negotiated improved APF of seed 000: its seven-step flow, vectorised over agents.

Step 1  conflict detection and warning from latency-compensated data (§2.1 dead reckoning,
        §2.2.1 UAV–UAV: distance, velocity-obstacle cone, t_c < τ; §2.2.2 UAV–obstacle: the
        predicted path sampled over τ).
Step 2–3 a LOW warning with other UAVs starts criticality negotiation (§2.3.5): threat R_ij,
        criticality E_i = Σ R_ij, broadcast every step.  The most critical UAV of a conflict
        resolves it and broadcasts its plan (the heading and speed it commands, held over the
        look-ahead).  A UAV outranked by a neighbor (higher E_j) keeps its course (no
        repulsion from that neighbor) on a LOW warning; it predicts its conflict against the
        neighbor's announced plan and keeps its course on a HIGH warning too when the plan
        resolves it (§3.1: "receiving this plan, determines that conflict is resolved and
        maintains its course").  Until the neighbor has answered (its E_j is still 0) it waits,
        but only while the time left before the HIGH threshold exceeds a round trip (twice the
        packet age plus one step): the rounds are bounded by the predicted collision time with
        the cumulative latency compensated.
Step 4  a HIGH warning, or a conflict with an obstacle, is resolved at once.
Step 5  total force: attraction, the goal-distance-weighted repulsion with λ1 and the adaptive
        gains (§2.3.2), the regulating force (§2.3.3) and, for U-shaped traps, attraction to a
        virtual target point (§2.3.4); a UAV that stalls (ours) scans for a new virtual target.
Step 6  force → bounded [v, ω, μ] (shared ``forces.force_to_action``); a turn on the spot keeps
        its side until the force is within 90° of the heading (``turn_side``, ours).
Step 7  repeat every step (the env loop).

The negotiation travels in the action's message slots over the env's link (same latency, loss
and range as the state broadcasts): slot 0 = tanh(E_i / criticality_scale), slot 1 = the
planned heading / π, slot 2 = a priority token drawn per agent at reset that breaks ties of E
(ours: seed 000 gives no tie rule, and a two-UAV conflict always ties because R_ij = R_ji),
slot 3 = the planned airspeed / v_max, or −1 when the UAV resolves no UAV conflict (no plan).

Normalisation of the exponential gains (seed 000 gives k_rep·exp(ρ_min) with ρ_min in metres,
which overflows): k_rep^obs = k_rep · exp(min(ρ_min, d¹)/d¹), i.e. ρ_min in units of the
threshold d¹, so the gain grows from k_rep to e·k_rep as the nearest obstacle recedes to d¹.
All force distances are in units of ``length_scale`` = d¹ = 100 m (see ``forces``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from apf_marl import _jit, _libm
from apf_marl._fast import stack_last
from apf_marl.controllers import compiled_negotiated as compiled
from apf_marl.controllers import forces
from apf_marl.controllers.base import Controller
from apf_marl.controllers.memory import RowMemory
from apf_marl.controllers.params import ApfParams, ControllerError
from apf_marl.controllers.compiled import Sensed
from apf_marl.controllers.perception import Perception
from apf_marl.world.obstacles import U_SHAPE

__all__ = ["Conflicts", "NegotiatedApf", "NegotiatedApfParams", "announced_plans", "criticality", "detect",
           "negotiation", "u_cavity_mask"]


@dataclass(frozen=True)
class NegotiatedApfParams(ApfParams):
    """Seed 000 §3 values and our documented choices (configs/apf_seed000.yaml)."""

    tau: float
    d1_obstacle: float
    d1_uav: float
    goal_exponent: float
    regulating_epsilon: float
    regulating_side: float
    virtual_target_step_deg: float
    high_warning_time: float
    path_samples: float
    criticality_scale: float
    virtual_target_release: float
    stall_window: float
    stall_distance: float
    prediction_speed: float = 0.0
    safety_margin: float = 0.0
    scan_retries: float = 1.0
    direct_in_uav_conflict: float = 1.0
    announce_plans: float = 1.0
    predict_obstacle_motion: float = 1.0

    def check(self, section: str) -> None:
        if self.goal_exponent < 1.0:
            raise ControllerError(f"{section}.goal_exponent: must be >= 1 (F2 diverges at the goal otherwise), "
                                  f"got {self.goal_exponent}")
        if self.tau <= 0 or self.path_samples < 2:
            raise ControllerError(f"{section}: tau must be > 0 and path_samples >= 2")
        if self.regulating_side not in (-1.0, 1.0):
            raise ControllerError(f"{section}.regulating_side: must be +1 or -1, got {self.regulating_side}")


def predicted_velocity(p: Perception, prediction_speed: float) -> np.ndarray:
    """Ground velocity ``(N, 3)`` with the airspeed raised to ``prediction_speed`` along the
    heading and flight-path angle (unchanged for a UAV already flying at least that fast)."""
    cg = np.cos(p.gamma)
    direction = stack_last(cg * np.cos(p.heading), cg * np.sin(p.heading), np.sin(p.gamma))
    return p.velocity + direction * np.maximum(prediction_speed - p.speed, 0.0)[:, None]


@dataclass(frozen=True)
class Conflicts:
    """Step 1's findings for N agents, and the exponents of step 5's adaptive gains."""

    path: np.ndarray  # (N, S, 3) the predicted path, relative
    obstacle: np.ndarray  # (N, M) conflict with each obstacle slot
    obstacle_time: np.ndarray  # (N, M) its t_c (inf: none)
    uav: np.ndarray  # (N, K) conflict with each neighbor slot
    uav_time: np.ndarray  # (N, K) its t_c
    criticality: np.ndarray  # (N,) E_i
    clearance: np.ndarray  # (N, M) clearance to each obstacle slot (inf: invalid)
    closest: np.ndarray  # (N, M, 3) the slots' closest surface points, relative
    gain_obstacle: np.ndarray  # (N,) min(ρ_min, d¹)/d¹ over obstacles: the adaptive gain's exponent
    gain_uav: np.ndarray  # (N,) the same over neighbors


def detect(p: Perception, c: NegotiatedApfParams, times: np.ndarray,
           uav_safe_distance: float | None = None) -> Conflicts:
    """Step 1, from latency-compensated data (seed 000 §2.1–§2.2), and E_i of step 2.

    Obstacles: the predicted path, sampled at ``times`` over τ but not past the goal; it is
    predicted at no less than ``prediction_speed`` along the heading (ours): a UAV that has just
    slowed down still means to fly on, and predicting from its momentary speed switches the
    obstacle conflict off and on between steps (chattering).  UAVs: ``forces.uav_conflicts`` with
    ``uav_safe_distance`` (default ``c.safe_distance``; the controller passes L_safe itself, its
    safety margin applies to obstacles only).
    """
    if uav_safe_distance is None:
        uav_safe_distance = c.safe_distance
    speed_now = np.maximum(p.speed, 1e-6)
    v_pred = predicted_velocity(p, c.prediction_speed)
    path = v_pred[:, None, :] * times[None, :, None]  # (N, S, 3) relative
    pred_speed = np.maximum(speed_now, c.prediction_speed)
    beyond_goal = (pred_speed[:, None] * times[None, :]) > p.goal_distance[:, None] + c.safe_distance
    # (ours, seed 000's future work) against obstacles moving on at their observed velocity
    clear_path = p.obstacles.distance(path, times if c.predict_obstacle_motion else None)  # (N, S, M)
    clear_path = np.where(beyond_goal[..., None], np.inf, clear_path)
    obs_conflict, obs_tc = forces.obstacle_conflicts(clear_path, times, c.safe_distance)
    uav_conflict, uav_tc, _ = forces.uav_conflicts(
        p.nb_position, p.velocity, p.nb_velocity, p.nb_valid, uav_safe_distance, c.tau
    )
    clearance, closest = p.obstacles.closest()
    _, dist_nb = forces.unit(-p.nb_position)
    dist_nb = np.where(p.nb_valid, dist_nb, np.inf)
    return Conflicts(
        path, obs_conflict, obs_tc, uav_conflict, uav_tc, criticality(p, uav_conflict), clearance, closest,
        np.minimum(np.min(clearance, axis=1, initial=np.inf), c.d1_obstacle) / c.d1_obstacle,
        np.minimum(np.min(dist_nb, axis=1, initial=np.inf), c.d1_uav) / c.d1_uav,
    )


def criticality(p: Perception, uav_conflict: np.ndarray) -> np.ndarray:
    """E_i = Σ_j R_ij over the neighbors in conflict, R_ij = ‖ξ_i − ξ_j‖ − (ξ_i − ξ_j)·(v_i − v_j)
    when they close in, else 0 (seed 000 §2.3.5): ``(N,)``."""
    d = -p.nb_position  # ξ_i − ξ_j
    v_rel = p.velocity[:, None, :] - p.nb_velocity
    dv = (d * v_rel).sum(axis=-1)
    threat = np.where(dv < 0.0, np.sqrt((d * d).sum(axis=-1)) - dv, 0.0)  # R_ij
    return (threat * uav_conflict).sum(axis=1)


def announced_plans(p: Perception, v_max: float, safe_distance: float, tau: float) -> tuple[np.ndarray, np.ndarray]:
    """Each neighbor's announced plan and whether it resolves the conflict: ``(has_plan,
    plan_clear)``, each ``(N, K)``.

    A neighbor that resolves a UAV conflict broadcasts its planned heading and airspeed
    (message slots 1 and 3); the receiver predicts the conflict (``forces.uav_conflicts``)
    with the neighbor flying that plan (its climb rate unchanged) instead of its present
    velocity: ``plan_clear`` where the planned paths keep 2 L_safe apart within τ.
    """
    has_plan = p.nb_valid & (p.nb_message[..., 3] >= 0.0)
    speed = p.nb_message[..., 3] * v_max
    angle = p.nb_message[..., 1] * np.pi
    plan_velocity = stack_last(speed * np.cos(angle), speed * np.sin(angle), p.nb_velocity[..., 2])
    conflict, _, _ = forces.uav_conflicts(p.nb_position, p.velocity, plan_velocity, has_plan, safe_distance, tau)
    return has_plan, has_plan & ~conflict


def negotiation(
    uav_conflict: np.ndarray, uav_tc: np.ndarray, e_msg: np.ndarray, p: Perception, token: np.ndarray,
    high_warning_time: float, dt: float, plan_clear: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Steps 2–4: which UAV conflicts each agent resolves itself ``(N, K)``, and whether it
    resolves any (then it broadcasts its plan) ``(N,)``.

    A conflict is HIGH when t_c ≤ ``high_warning_time``, else LOW.  The agent keeps its course
    for a neighbor that reports a higher criticality (ties broken by the priority token) on a
    LOW warning, and on a HIGH one too when that neighbor's announced plan resolves the
    conflict (``announced_plans``; not within 2 L_safe, t_c = 0); it waits for a neighbor that
    has not answered yet while the time left before the HIGH threshold exceeds a round trip;
    otherwise it resolves.  ``e_msg`` is the agent's own broadcast criticality,
    tanh(E_i / criticality_scale).
    """
    nb_age = p.nb_age
    high = uav_conflict & (uav_tc <= high_warning_time)
    low = uav_conflict & ~high
    nb_e, nb_token = p.nb_message[..., 0], p.nb_message[..., 2]
    engaged = nb_e > 0.0  # the neighbor has detected conflicts and told us its E_j
    tie = np.abs(nb_e - e_msg[:, None]) <= 1e-3
    outranked = engaged & ((nb_e > e_msg[:, None] + 1e-3) | (tie & (nb_token > token[:, None])))
    round_trip = 2.0 * (nb_age + dt)
    can_wait = (uav_tc - high_warning_time) > round_trip
    planned = outranked & plan_clear & (uav_tc > 0.0)  # the announced plan resolves it: keep course
    yield_to = planned | (low & (outranked | (~engaged & can_wait)))
    resolve = uav_conflict & ~yield_to
    return resolve, resolve.any(axis=1)


def u_cavity_mask(points: np.ndarray, p: Perception) -> np.ndarray:
    """Whether relative points ``(N, S, 3)`` lie inside the cavity of a sensed U-shape: ``(N, S)``.

    The cavity is the region enclosed by the U's three walls (within its height).
    """
    g = p.obstacles
    if not g.any or not g.has_box:
        return np.zeros(points.shape[:2], dtype=bool)
    is_u = g.valid & (g.kind == U_SHAPE)  # (N, M)
    if not is_u.any():
        return np.zeros(points.shape[:2], dtype=bool)
    rel = points[:, :, None, :] - g.center[:, None, :, :]  # (N, S, M, 3)
    c, s = g.box_cos[:, None, :, 0], g.box_sin[:, None, :, 0]
    lx = c * rel[..., 0] + s * rel[..., 1]
    ly = c * rel[..., 1] - s * rel[..., 0]
    depth = 2.0 * (g.box_half[:, :, 1, 0] + g.box_half[:, :, 0, 0])  # arm length + base thickness
    width = 2.0 * g.box_half[:, :, 0, 1]
    thick = 2.0 * g.box_half[:, :, 0, 0]
    height = g.half_height
    inside = (
        (lx > (-depth / 2 + thick)[:, None]) & (lx < (depth / 2)[:, None])
        & (np.abs(ly) < (width / 2 - thick)[:, None]) & (np.abs(rel[..., 2]) <= height[:, None])
    )
    return (inside & is_u[:, None, :]).any(axis=-1)


class NegotiatedApf(Controller):
    """Seed 000's negotiated improved APF (the project's flagship baseline)."""

    name = "negotiated_apf"
    Params = NegotiatedApfParams

    def __init__(self, env=None, **kwargs) -> None:
        super().__init__(env, **kwargs)
        if self.layout.message_size < 4:
            raise ControllerError(
                f"negotiated_apf needs link.message_size >= 4 (criticality, planned heading, priority, "
                f"planned speed), got {self.layout.message_size}"
            )
        # the controller plans with L_safe + safety_margin (ours): conflicts, the scan's checks
        self.planning = replace(self.params, safe_distance=self.params.safe_distance + self.params.safety_margin)
        c = self.planning
        self._path_times = np.linspace(0.0, c.tau, int(c.path_samples))
        self._regulating_cos = float(np.cos(np.pi - c.regulating_epsilon))  # as forces.regulating_force forms it
        self._stall_window = max(1, int(round(c.stall_window / self.dt)))
        names = compiled.NegotiatedParams._fields
        derived = {"regulating_cos": self._regulating_cos, "v_max": float(self.high[0]),
                   "safe_uav": self.params.safe_distance}  # UAV conflicts and plans keep L_safe itself
        self.kernel_params = compiled.NegotiatedParams(
            **{k: float(derived[k] if k in derived else getattr(c, k)) for k in names})
        self._kernel_params = tuple(self.kernel_params)  # as the kernel takes it (a plain tuple)
        lay = self.layout
        self._slots = tuple(compiled.ObservationSlots(lay.neighbor_slice.start, lay.n_neighbors,
                                                      lay.obstacle_slice.start, lay.n_obstacles, lay.message_size))

    # -- memory ---------------------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> None:
        """Forget every agent's memory; ``seed`` seeds the priority tokens."""
        super().reset(seed)
        # per agent: its priority token, its virtual target (absolute) and whether it holds one,
        # the stall test's anchor, whether it is set and the steps since, the side of a turn
        self.memory = RowMemory(
            token=((), np.float64), target=((3,), np.float64), active=((), np.bool_), anchor=((3,), np.float64),
            anchored=((), np.bool_), age=((), np.int64), turn=((), np.float64),
        )

    def _new_agent(self, row: int) -> None:
        """A new agent's priority token, drawn from the controller's seeded generator."""
        self.memory.arrays["token"][row] = self.rng.uniform(-1.0, 1.0)

    def _stalled(self, rows: np.ndarray, position: np.ndarray) -> np.ndarray:
        """Per agent: moved less than ``stall_distance`` over the last ``stall_window`` (ours:
        a force equilibrium the regulating force did not break, or a virtual target out of
        reach, is a potential well too, and triggers a new sector scan)."""
        m = self.memory.arrays
        fresh = ~m["anchored"][rows]
        m["anchor"][rows[fresh]] = position[fresh]
        m["age"][rows[fresh]] = 0
        m["anchored"][rows] = True
        m["age"][rows] += 1
        due = m["age"][rows] >= self._stall_window
        moved = position - m["anchor"][rows]
        stalled = due & (np.sqrt((moved * moved).sum(axis=1)) < self.params.stall_distance)
        m["anchor"][rows[due]] = position[due]
        m["age"][rows[due]] = 0
        return stalled

    # -- the flow -------------------------------------------------------------------------------
    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        """The seven steps (:meth:`_act_batch`); with ``announce_plans`` = 0 (an ablation) the plan
        slots are sent empty (heading 0, speed −1: no plan)."""
        out = self._act_batch(observations, agents)
        if not self.params.announce_plans:
            out[:, 4], out[:, 6] = 0.0, -1.0
        return out

    def _act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        """The seven steps for all agents: :meth:`_plan` (steps 1–4 and the trap test), then
        :meth:`_finish` (the virtual-target scan, steps 5–6, the messages).  With the kernels,
        one call of ``compiled_negotiated.act`` does all of it from the observations, except in a
        step where some agent is trapped: then the sector scan runs here, in numpy."""
        rows = self.memory.rows(agents, self._new_agent)
        if not self.params.turn_memory:
            self.memory.arrays["turn"][rows] = 0.0
        if not _jit.ENABLED:
            p = Perception.from_batch(observations, self.layout, compensate=True)
            return self._finish(p, rows, *self._plan(p, rows))
        memory = compiled.NegotiatedMemory(**self.memory.arrays)
        obs = np.ascontiguousarray(observations, dtype=np.float64)
        done, out = compiled.act(obs, self._slots, self._path_times, rows, tuple(memory), self._stall_window,
                                 self._kernel_params, self._command_settings())
        if done:
            return out
        # an agent is trapped and scans for a virtual target (numpy): the plan again, then the rest
        p = Perception.from_batch(obs, self.layout, compensate=True)
        g = p.obstacles
        sensed = Sensed(p.heading, p.gamma, p.velocity, p.speed, p.position, p.goal, p.goal_distance, p.nb_position,
                        p.nb_velocity, p.nb_valid, p.nb_message, p.nb_age, g.kernel_tables(), g.kind, g.has_box)
        planned = compiled.plan(sensed, self._path_times, rows, memory, self._stall_window, self.kernel_params,
                                self.dt)
        memory.anchor[rows], memory.age[rows], memory.anchored[rows] = planned.anchor, planned.age, True
        return self._finish(p, rows, Conflicts(*planned.found), planned.e_msg, planned.token, planned.resolve,
                            planned.intent, planned.vt_active, planned.vt_rel, planned.trap)

    def _command_settings(self) -> tuple:
        """A ``compiled_negotiated.CommandSettings``'s fields as the kernel takes them (a plain tuple)."""
        return (self.low, self.high, float(self.gamma_bounds[0]), float(self.gamma_bounds[1]), self.dt,
                self.response_time, self.speed_gain, self.action_size)

    def _plan(self, p: Perception, rows: np.ndarray) -> tuple:
        """Steps 1–4, the release of reached virtual targets and the trap test (numpy; the kernel
        is ``compiled_negotiated.plan``): ``(found, e_msg, token, resolve, intent, vt_active,
        vt_rel, trap)``, virtual targets relative."""
        c = self.planning
        m = self.memory.arrays
        token = m["token"][rows]

        # Step 1: conflict detection.
        found = detect(p, c, self._path_times, self.params.safe_distance)

        # Steps 2–4: warning levels and criticality negotiation.
        e_msg = _libm.tanh(found.criticality / c.criticality_scale)
        _, plan_clear = announced_plans(p, float(self.high[0]), self.params.safe_distance, c.tau)
        resolve, intent = negotiation(found.uav, found.uav_time, e_msg, p, token, c.high_warning_time, self.dt,
                                      plan_clear)

        # Step 5's virtual target for U-shaped traps (§2.3.4): released when reached; a new one is
        # scanned for when the UAV stalls or its predicted path enters a U's cavity.
        vt_rel = m["target"][rows] - p.position
        vt_active = m["active"][rows] & ~(np.sqrt((vt_rel * vt_rel).sum(axis=1)) <= c.virtual_target_release)
        trap = self._stalled(rows, p.position)
        if p.obstacles.has_box:  # a U-shape's cavity on the predicted path (none without boxes)
            trap = (~vt_active & u_cavity_mask(found.path, p).any(axis=1)) | trap
        return found, e_msg, token, resolve, intent, vt_active, vt_rel, trap

    def _finish(
        self, p: Perception, rows: np.ndarray, found: Conflicts, e_msg: np.ndarray, token: np.ndarray,
        resolve: np.ndarray, intent: np.ndarray, vt_active: np.ndarray, vt_rel: np.ndarray, trap: np.ndarray,
    ) -> np.ndarray:
        """The virtual-target scan of trapped agents, then steps 5–6 and the messages for the link."""
        m = self.memory.arrays
        if trap.any():
            vt_rel = vt_rel.copy()
            vt_rel[trap] = self._scan_virtual_target(p, trap)
            vt_active = vt_active | trap
        m["active"][rows] = vt_active
        m["target"][rows] = np.where(vt_active[:, None], p.position + vt_rel, 0.0)
        target = np.where(vt_active[:, None], vt_rel, p.goal)
        turn = m["turn"][rows]  # the side of a turn on the spot, updated for the next step
        out = np.zeros((target.shape[0], self.action_size), dtype=np.float32)
        command, course = self._command(p, target, found, resolve, turn)
        out[:, :3] = command
        out[:, 3] = e_msg
        out[:, 4] = np.where(intent, course / np.pi, 0.0)
        out[:, 5] = token
        out[:, 6] = np.where(intent, (command[:, 0] + 1.0) * 0.5, -1.0)
        m["turn"][rows] = turn
        return out

    def _command_loops(self, found: Conflicts) -> tuple[np.ndarray, np.ndarray]:
        """Per agent: the heading loop's response time and the speed loop's gain; direct (dt, 1)
        for an agent in a UAV conflict (``direct_in_uav_conflict``, ours): the negotiation assumes
        that the UAV resolving a conflict turns at once, and with the loops' lag the resolver of a
        crossing swerved 120–240 m instead of 10–15 m (docs/controllers/negotiated_apf.md)."""
        direct = found.uav.any(axis=1) & (self.params.direct_in_uav_conflict > 0.0)
        return np.where(direct, self.dt, self.response_time), np.where(direct, 1.0, self.speed_gain)

    def _command(
        self, p: Perception, target: np.ndarray, found: Conflicts, resolve: np.ndarray, turn: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Step 5's total force toward the relative ``target``, turned into the bounded command of
        step 6 (``turn``, the side of each turn on the spot, is updated in place), and the force's
        horizontal direction (the planned heading); numpy."""
        c = self.planning
        scale = c.length_scale
        n = target.shape[0]
        # adaptive gains k_rep·exp(min(ρ_min, d¹)/d¹) (§2.3.2, normalisation in the module doc)
        e_obs, e_uav = _libm.exp(found.gain_obstacle), _libm.exp(found.gain_uav)
        k_obs, k_uav = c.k_rep * e_obs, c.k_rep * e_uav
        t_dist = np.sqrt((target * target).sum(axis=1))
        u_target = target / np.maximum(t_dist, 1e-12)[:, None]
        f_att = forces.attraction(target, c.k_att, scale)
        away, _ = forces.unit(-found.closest)
        lam_obs = forces.conflict_coefficient(found.obstacle_time, c.tau, found.obstacle)
        f1o, f2o = forces.goal_weighted_repulsion(
            away, found.clearance, u_target[:, None, :], t_dist[:, None], k_obs[:, None] * lam_obs,
            c.influence_obstacle, c.goal_exponent, scale,
        )
        f_rep1, f_rep2 = f1o.sum(axis=1), f2o.sum(axis=1)
        if p.nb_position.shape[1]:
            away_nb, dist_nb = forces.unit(-p.nb_position)
            dist_nb = np.where(p.nb_valid, dist_nb, np.inf)
            lam_uav = forces.conflict_coefficient(found.uav_time, c.tau, resolve)
            f1u, f2u = forces.goal_weighted_repulsion(
                away_nb, dist_nb, u_target[:, None, :], t_dist[:, None], k_uav[:, None] * lam_uav,
                c.influence_uav, c.goal_exponent, scale,
            )
            f_rep1, f_rep2 = f_rep1 + f1u.sum(axis=1), f_rep2 + f2u.sum(axis=1)
        f_ct = forces.regulating_force(f_rep1, f_att, c.regulating_epsilon, np.full(n, c.regulating_side))
        total = f_att + f_rep1 + f_rep2 + f_ct
        response, gain = self._command_loops(found)
        command = forces.force_to_action(
            total, p.heading, p.gamma, self.low, self.high, self.gamma_bounds, response, c.force_saturation, turn,
            p.speed, gain,
        )
        horiz = np.sqrt(total[:, 0] * total[:, 0] + total[:, 1] * total[:, 1])
        course = np.where(horiz > 1e-12, _libm.arctan2(total[:, 1], total[:, 0]), p.heading)
        return command, course

    def _scan_virtual_target(self, p: Perception, trapped: np.ndarray) -> np.ndarray:
        """§2.3.4 sector scan for the ``trapped`` agents (a mask over the batch): radius = the
        largest distance to the sensed obstacles' far sides.  Returns their targets
        ``(len(trapped agents), 3)``, relative.  Only the trapped agents are scanned; the
        spacing of the samples along each candidate segment is set by the farthest candidate of
        the whole batch, as when every agent was scanned (a step's result does not depend on
        which agents pay for the scan)."""
        c = self.planning
        g = p.obstacles
        if g.any:
            far = np.where(g.valid, np.sqrt((g.center * g.center).sum(axis=-1)) + g.bounding_radius(), 0.0)
            radius = np.maximum(far.max(axis=1), c.influence_obstacle * 0.25)
        else:  # nothing sensed (a stall among UAVs): a target a quarter of ρ0 ahead
            radius = np.full(p.position.shape[0], c.influence_obstacle * 0.25)
        rows = np.flatnonzero(trapped)
        q = p.take(rows)
        lo, hi = np.asarray(self.scenario.bounds.min, float), np.asarray(self.scenario.bounds.max, float)

        def clearance_of(points: np.ndarray, length: float) -> np.ndarray:
            # a candidate counts only if the straight segment to it stays clear of every
            # obstacle, and it lies neither in a U's cavity nor outside the field (ours)
            # samples at most L_safe apart along segments up to ``length``, so that no wall
            # (however thin) slips between them
            frac = np.linspace(0.0, 1.0, max(10, int(np.ceil(length / c.safe_distance)) + 1))[1:]
            seg = points[:, :, None, :] * frac[None, None, :, None]  # (N, S, F, 3)
            n_, s_, f_, _ = seg.shape
            d_seg = np.min(q.obstacles.distance(seg.reshape(n_, s_ * f_, 3)), axis=-1,
                           initial=np.inf).reshape(n_, s_, f_)
            end_clear = d_seg[..., -1]
            absolute = q.position[:, None, :] + points
            outside = ((absolute < lo + c.safe_distance) | (absolute > hi - c.safe_distance)).any(axis=-1)
            blocked = (d_seg.min(axis=-1) < 2.0 * c.safe_distance) | u_cavity_mask(points, q) | outside
            return np.where(blocked, -np.inf, end_clear)

        # §2.3.4 at the full radius first; where every candidate there is blocked, the scan is
        # repeated at shorter radii (ours), so a UAV deep in a cavity still finds the way out
        targets = usable = None
        for shrink in (1.0, 0.5, 0.25, 0.125) if c.scan_retries else (1.0,):
            candidates = forces.scan_points(p.heading, radius * shrink, c.virtual_target_step_deg)
            length = float(np.sqrt((candidates * candidates).sum(axis=-1)).max(initial=0.0))
            t, f = forces.virtual_target_scan(
                q.heading, radius[rows] * shrink, lambda pts: clearance_of(pts, length), c.influence_obstacle,
                c.virtual_target_step_deg,
            )
            ok = f | np.isfinite(clearance_of(t[:, None, :], length)[:, 0])
            if targets is None:
                targets, usable = t, ok
            else:
                take = ~usable & ok
                targets = np.where(take[:, None], t, targets)
                usable = usable | ok
            if usable.all():
                break
        return targets
