"""The papers' metrics, from a recorded :class:`~apf_marl.rollout.Episode` (docs/metrics.md).

Per agent: success, collision kind, path length (seed 003 eq. 19), steps and time to goal
(iterations N), minimum separation and clearance, energy E = ∫P dt (seed 003 eq. 20 with the
rotary-wing model of Zeng, Xu & Zhang 2019 or the fixed-wing model of Zeng & Zhang 2017),
heading and climb-angle changes (seed 003), RMSE against the straight start–goal line (seed 002
eq. 11), maneuvering (seed 000 §3.1), safe success and the time spent inside L_safe (seed 000 §1:
the safety distance is a constraint) and the failure mode.  Per episode: the aggregate over
agents.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from apf_marl.rollout import Episode
from apf_marl.world.angles import wrap_angle
from apf_marl.world.power import G, FixedWing, RotaryWing, propulsion_power

__all__ = [
    "AGGREGATIONS",
    "AgentMetrics",
    "EpisodeMetrics",
    "FAILURE_MODES",
    "FailureCriteria",
    "RotaryWing",
    "FixedWing",
    "agent_metrics",
    "angle_changes",
    "energy",
    "energy_seed003",
    "episode_metrics",
    "failure_mode",
    "formation_errors",
    "formation_slots",
    "formation_summary",
    "lsafe_violation_time",
    "max_curvature",
    "path_length",
    "propulsion_power",
    "rmse_to_line",
]

def path_length(positions: np.ndarray) -> float:
    """J_length = Σ ‖p_{k+1} − p_k‖ over the valid samples, 3D (seed 003 eq. 19)."""
    p = positions[~np.isnan(positions).any(axis=1)]
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def rmse_to_line(positions: np.ndarray, start: np.ndarray, goal: np.ndarray) -> float:
    """RMSE of the trajectory's distance to the start–goal segment (seed 002 eq. 11, with the
    straight line as the reference trajectory)."""
    p = positions[~np.isnan(positions).any(axis=1)]
    ab = goal - start
    t = np.clip((p - start) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    d = np.linalg.norm(p - (start + t[:, None] * ab), axis=1)
    return float(np.sqrt(np.mean(d**2))) if len(d) else 0.0


def max_lateral_deviation(positions: np.ndarray, start: np.ndarray, goal: np.ndarray) -> float:
    """Largest distance from the infinite start–goal line (seed 000 §3.1: maneuvering if > L_safe)."""
    p = positions[~np.isnan(positions).any(axis=1)]
    u = (goal - start) / max(np.linalg.norm(goal - start), 1e-12)
    r = p - start
    return float(np.linalg.norm(r - np.outer(r @ u, u), axis=1).max()) if len(p) else 0.0


def angle_changes(angles: np.ndarray, threshold: float, wrap: bool = True) -> tuple[float, float, int]:
    """(total |Δθ|, largest per-step |Δθ|, number of steps with |Δθ| > threshold), radians.

    Seed 003's angle-change metrics; headings are wrapped to (−π, π] before differencing.
    """
    a = angles[~np.isnan(angles)]
    if len(a) < 2:
        return 0.0, 0.0, 0
    d = np.diff(a)
    if wrap:
        d = wrap_angle(d)
    d = np.abs(d)
    return float(d.sum()), float(d.max()), int((d > threshold).sum())


def max_curvature(positions: np.ndarray) -> float:
    """The largest curvature of the ground track in the horizontal plane, 1/m: |Δψ| / step length
    over consecutive steps (ψ the track direction), steps shorter than 1 mm left out.  For a fixed
    wing it is at most 1/R_min = g·tan(φ_max)/v²."""
    p = positions[~np.isnan(positions).any(axis=1)][:, :2]
    step = np.diff(p, axis=0)
    length = np.sqrt((step * step).sum(axis=1))
    moving = length > 1e-3
    if moving.sum() < 2:
        return 0.0
    psi = np.arctan2(step[moving, 1], step[moving, 0])
    turn = np.abs(wrap_angle(np.diff(psi)))
    arc = 0.5 * (length[moving][1:] + length[moving][:-1])
    return float((turn / arc).max())


def formation_slots(ep: Episode) -> np.ndarray:
    """``(T', N, 3)`` every agent's slot p_L + R(φ)·offset at every step, φ the leader's heading
    (``formation_frame`` leader) or 0 (world); the leader's slot is the leader."""
    lead = ep.formation_leader
    p_l = ep.positions[:, lead]
    phi = ep.headings[:, lead] if ep.formation_frame == "leader" else np.zeros(len(p_l))
    c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
    off = ep.formation_offsets[None, :, :]
    return np.stack([p_l[:, None, 0] + c * off[..., 0] - s * off[..., 1],
                     p_l[:, None, 1] + s * off[..., 0] + c * off[..., 1],
                     p_l[:, None, 2] + off[..., 2]], axis=-1)


def formation_errors(ep: Episode) -> np.ndarray:
    """``(T', N)`` each agent's distance from its formation slot (:func:`formation_slots`) at every
    step the leader and that agent both fly (NaN elsewhere; the leader's own row is NaN); T' runs
    to the leader's end."""
    err = np.linalg.norm(ep.positions - formation_slots(ep), axis=-1)
    err[:, ep.formation_leader] = np.nan
    return err


def formation_summary(ep: Episode) -> tuple[float, float, float]:
    """(RMS distance of the followers from their slots over time, the same at the last step all
    fly, the time from which every follower stays within ``formation_tolerance`` of its slot)
    — seed 004's formation measures; NaN without a formation (or never formed)."""
    if ep.formation_offsets is None or len(ep.agents) < 2:
        return float("nan"), float("nan"), float("nan")
    err = formation_errors(ep)
    followers = np.delete(err, ep.formation_leader, axis=1)
    both = ~np.isnan(followers).any(axis=1)
    if not both.any():
        return float("nan"), float("nan"), float("nan")
    window = followers[both]
    rms = float(np.sqrt(np.mean(window**2)))
    final = float(np.sqrt(np.mean(window[-1] ** 2)))
    inside = (window <= ep.formation_tolerance).all(axis=1)
    if not inside[-1]:
        return rms, final, float("nan")
    last_out = np.flatnonzero(~inside)
    first_in = int(last_out[-1]) + 1 if last_out.size else 0
    return rms, final, float(np.flatnonzero(both)[first_in] * ep.dt)


def energy(velocities: np.ndarray, dt: float, kind: str = "rotary", rotary: RotaryWing = RotaryWing(),
           fixed: FixedWing = FixedWing()) -> float:
    """E = ∫ P dt (seed 003 eq. 20), rectangle rule over the valid steps, P the
    :func:`propulsion_power` of each step."""
    v = velocities[~np.isnan(velocities).any(axis=1)]
    if len(v) < 2:
        return 0.0
    return float(propulsion_power(v[:-1], v[1:], dt, kind, rotary, fixed).sum() * dt)


def energy_seed003(velocities: np.ndarray, dt: float, rotary: RotaryWing = RotaryWing()) -> float:
    """Seed 003's energy E = ∫ P dt (eq. 20) with P from the horizontal speed and acceleration
    only, as the paper describes its ref. [36] (which could not be read; the model is ours):
    P = P(V_h) of Zeng, Xu & Zhang 2019 + m |v_h · a_h| — speeding up and braking both draw
    battery power (no regeneration); climb and vertical motion are not counted.  Whatever the
    UAV kind: seed 003's UAV is a multirotor."""
    v = velocities[~np.isnan(velocities).any(axis=1)][:, :2]
    if len(v) < 2:
        return 0.0
    a = np.diff(v, axis=0) / dt
    v_mid = 0.5 * (v[1:] + v[:-1])
    p = rotary.power(np.linalg.norm(v_mid, axis=1)) + rotary.weight / G * np.abs((v_mid * a).sum(axis=1))
    return float(p.sum() * dt)


FAILURE_MODES = (
    "none", "collision_obstacle", "collision_uav", "out_of_bounds", "stall_near_goal", "stall_in_u", "stall",
    "oscillation", "timeout_moving",
)
"""Failure modes in order of precedence: an episode reports the first one any agent has."""


@dataclass(frozen=True)
class FailureCriteria:
    """Thresholds of the time-out failure modes (docs/metrics.md), ours.

    Over the last ``window`` seconds of an agent that ran out of time: it made no progress if its
    net displacement stayed below ``progress_fraction`` · v_max · window, and it kept moving if
    its path over the window exceeds ``motion_fraction`` · v_max · window.
    """

    window: float = 60.0
    progress_fraction: float = 0.1
    motion_fraction: float = 0.25
    near_goal: float = 400.0
    """A stall this close to its goal (m) is ``stall_near_goal``: the goal lies within the obstacle
    influence range ρ0 = 400 m of seed 000 (the goal-unreachable-near-obstacles case)."""


def lsafe_violation_time(clearances: np.ndarray, separations: np.ndarray, safe_distance: float, dt: float) -> float:
    """Seconds spent closer than L_safe to an obstacle surface or another UAV: samples ``(T + 1,)``
    of one agent (NaN after it ended) where either distance is below ``safe_distance``, times dt."""
    with np.errstate(invalid="ignore"):
        close = (clearances < safe_distance) | (separations < safe_distance)
    return float(np.count_nonzero(close) * dt)


def failure_mode(event: str | None, positions: np.ndarray, goal: np.ndarray, dt: float, max_speed: float,
                 in_u_cavity: bool, criteria: FailureCriteria = FailureCriteria()) -> str:
    """One agent's failure mode (``FAILURE_MODES``) from its event and recorded positions.

    ``goal`` → ``none``; a collision or bounds exit → its kind; a time-out (or an agent still
    flying when the recording stopped) that made no net progress over the last window →
    ``stall_in_u`` inside a U's cavity, else ``stall_near_goal`` within ``near_goal`` of the
    goal, else ``oscillation`` if it kept moving, else ``stall``; one that still made progress →
    ``timeout_moving``.
    """
    if event == "goal":
        return "none"
    if event in ("obstacle", "uav"):
        return f"collision_{event}"
    if event == "out_of_bounds":
        return "out_of_bounds"
    p = positions[~np.isnan(positions).any(axis=1)]
    if len(p) < 2:
        return "stall"
    w = p[-(int(round(criteria.window / dt)) + 1):]
    span = (len(w) - 1) * dt
    net = float(np.linalg.norm(w[-1] - w[0]))
    moved = float(np.linalg.norm(np.diff(w, axis=0), axis=1).sum())
    if net >= criteria.progress_fraction * max_speed * span:
        return "timeout_moving"
    if in_u_cavity:
        return "stall_in_u"
    if np.linalg.norm(goal - p[-1]) <= criteria.near_goal:
        return "stall_near_goal"
    return "oscillation" if moved > criteria.motion_fraction * max_speed * span else "stall"


@dataclass(frozen=True)
class AgentMetrics:
    agent: str
    success: bool
    safe: bool
    lsafe_violation_time: float
    failure_mode: str
    event: str | None
    path_length: float
    steps: int
    time_to_goal: float
    min_separation: float
    min_clearance: float
    energy: float
    energy_seed003: float
    heading_change: float
    heading_change_max: float
    heading_changes: int
    climb_change: float
    climb_change_max: float
    climb_changes: int
    rmse: float
    max_deviation: float
    maneuvering: bool
    max_curvature: float


AGGREGATIONS = ("rate", "sum", "counts", "mean", "mean of successes", "min", "median")
"""How ``evaluation.summarize`` may aggregate an :class:`EpisodeMetrics` field over episodes:
``rate`` the share of True with its Wilson CI (``<name>_rate``, ``_ci_low``, ``_ci_high``);
``sum`` the total (``<name>``); ``counts`` one count per value (``failures_<mode>`` for the failure
mode); ``mean`` and ``mean of successes`` the mean, std and bootstrap CI over all or over the
successful episodes (``<name>_mean``, ``_std``, ``_ci_low``, ``_ci_high``); ``min`` and ``median``
over all episodes (``<name>_min``, ``<name>_median``)."""


def _metric(*summary: str) -> Any:
    """A field of :class:`EpisodeMetrics` with the aggregations its summary shows (none: the CSV only)."""
    assert all(s in AGGREGATIONS for s in summary), summary
    return field(metadata={"summary": summary})


@dataclass(frozen=True)
class EpisodeMetrics:
    """One row of episodes.csv (timings: ``act_time`` per step and ``wall_time``, s).

    This dataclass is the schema: episodes.csv has one column per field (after the job's
    columns, ``evaluation.COLUMNS``), typed by its annotation, and ``evaluation.summarize``
    aggregates each field as its ``summary`` metadata says (:data:`AGGREGATIONS`).  A new metric
    is one field here and the line of :func:`episode_metrics` that computes it."""

    success: bool = _metric("rate")
    safe_success: bool = _metric("rate")
    agents: int = _metric()
    agents_succeeded: int = _metric()  # agent_success_rate = Σ agents_succeeded / Σ agents
    lsafe_violation_time: float = _metric("mean")
    failure_mode: str = _metric("counts")
    collisions: int = _metric("sum")
    collisions_obstacle: int = _metric("sum")
    collisions_uav: int = _metric("sum")
    out_of_bounds: int = _metric("sum")
    path_length: float = _metric("mean of successes")
    steps: int = _metric()
    time_to_goal: float = _metric("mean of successes")
    min_separation: float = _metric("mean", "min")
    min_clearance: float = _metric("mean", "min")
    energy: float = _metric("mean of successes")
    energy_seed003: float = _metric("mean of successes")
    heading_change: float = _metric("mean of successes")
    heading_change_max: float = _metric()
    heading_changes: int = _metric()
    climb_change: float = _metric()
    rmse: float = _metric("mean of successes")
    maneuvering_agents: int = _metric("mean")
    max_curvature: float = _metric()
    formation_error: float = _metric("mean")
    formation_error_final: float = _metric("mean")
    formation_time: float = _metric()
    act_time: float = _metric("mean")
    wall_time: float = _metric("mean", "median")

    def row(self) -> dict[str, Any]:
        return asdict(self)


def agent_metrics(ep: Episode, i: int, angle_threshold: float = np.deg2rad(1.0)) -> AgentMetrics:
    name = ep.agents[i]
    pos = ep.positions[:, i]
    event = ep.events[name]
    steps = ep.end_step.get(name, ep.steps)
    success = event == "goal"
    min_sep, min_clear = float(ep.min_separation_agent[i]), float(ep.min_clearance_agent[i])
    if ep.clearances is not None:
        violation = lsafe_violation_time(ep.clearances[:, i], ep.separations[:, i], ep.safe_distance, ep.dt)
    else:  # an Episode built without per-step distances
        violation = float("nan")
    in_u = bool(ep.final_in_u[i]) if ep.final_in_u is not None else False
    h = angle_changes(ep.headings[:, i], angle_threshold)
    g = angle_changes(ep.gammas[:, i], angle_threshold, wrap=False)
    dev = max_lateral_deviation(pos, ep.starts[i], ep.goals[i])
    return AgentMetrics(
        agent=name,
        success=success,
        safe=min_sep >= ep.safe_distance and min_clear >= ep.safe_distance,
        lsafe_violation_time=violation,
        failure_mode=failure_mode(event, pos, ep.goals[i], ep.dt, ep.max_speed, in_u),
        event=event,
        path_length=path_length(pos),
        steps=steps,
        time_to_goal=steps * ep.dt if success else float("nan"),
        min_separation=min_sep,
        min_clearance=min_clear,
        energy=energy(ep.velocities[:, i], ep.dt, ep.uav_kind),
        energy_seed003=energy_seed003(ep.velocities[:, i], ep.dt),
        heading_change=h[0],
        heading_change_max=h[1],
        heading_changes=h[2],
        climb_change=g[0],
        climb_change_max=g[1],
        climb_changes=g[2],
        rmse=rmse_to_line(pos, ep.starts[i], ep.goals[i]),
        max_deviation=dev,
        maneuvering=dev > ep.safe_distance,
        max_curvature=max_curvature(pos),
    )


def episode_metrics(ep: Episode, angle_threshold: float = np.deg2rad(1.0)) -> EpisodeMetrics:
    """Aggregate over agents: success = all agents; safe success = success with every agent
    keeping L_safe throughout; lengths, energies and angle changes are per-agent means;
    separations and clearances are minima; steps the longest; L_safe violation time the sum;
    the failure mode the first in ``FAILURE_MODES`` order that any agent has."""
    per = [agent_metrics(ep, i, angle_threshold) for i in range(len(ep.agents))]
    events = [m.event for m in per]
    times = [m.time_to_goal for m in per]
    success = all(m.success for m in per)
    return EpisodeMetrics(
        success=success,
        safe_success=success and all(m.safe for m in per),
        agents=len(per),
        agents_succeeded=sum(m.success for m in per),
        lsafe_violation_time=float(sum(m.lsafe_violation_time for m in per)),
        failure_mode=min((m.failure_mode for m in per if m.failure_mode != "none"), key=FAILURE_MODES.index,
                         default="none"),
        collisions=ep.collisions,
        collisions_obstacle=events.count("obstacle"),
        collisions_uav=events.count("uav"),
        out_of_bounds=events.count("out_of_bounds"),
        path_length=float(np.mean([m.path_length for m in per])),
        steps=max(m.steps for m in per),
        time_to_goal=float(np.max(times)) if all(np.isfinite(times)) else float("nan"),
        min_separation=min(m.min_separation for m in per),
        min_clearance=min(m.min_clearance for m in per),
        energy=float(np.mean([m.energy for m in per])),
        energy_seed003=float(np.mean([m.energy_seed003 for m in per])),
        heading_change=float(np.mean([m.heading_change for m in per])),
        heading_change_max=max(m.heading_change_max for m in per),
        heading_changes=int(sum(m.heading_changes for m in per)),
        climb_change=float(np.mean([m.climb_change for m in per])),
        rmse=float(np.mean([m.rmse for m in per])),
        maneuvering_agents=sum(m.maneuvering for m in per),
        max_curvature=max(m.max_curvature for m in per),
        **dict(zip(("formation_error", "formation_error_final", "formation_time"), formation_summary(ep))),
        act_time=ep.act_time,
        wall_time=ep.wall_time,
    )
