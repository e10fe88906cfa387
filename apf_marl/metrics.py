"""The papers' metrics, from a recorded :class:`~apf_marl.rollout.Episode` (docs/metrics.md).

Per agent: success, collision kind, path length (seed 003 eq. 19), steps and time to goal
(iterations N), minimum separation and clearance, energy E = ∫P dt (seed 003 eq. 20 with the
rotary-wing model of Zeng, Xu & Zhang 2019 or the fixed-wing model of Zeng & Zhang 2017),
heading and climb-angle changes (seed 003), RMSE against the straight start–goal line (seed 002
eq. 11) and maneuvering (seed 000 §3.1).  Per episode: the aggregate over agents.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from apf_marl.rollout import Episode

__all__ = [
    "AgentMetrics",
    "EpisodeMetrics",
    "RotaryWing",
    "FixedWing",
    "agent_metrics",
    "angle_changes",
    "episode_metrics",
    "path_length",
    "rmse_to_line",
]

G = 9.81


@dataclass(frozen=True)
class RotaryWing:
    """Rotary-wing propulsion power (Zeng, Xu & Zhang, IEEE TWC 18(4), 2019, eq. 12) with its
    default parameters: W = 20 N, ρ = 1.225 kg/m³, R = 0.4 m, A = 0.503 m², Ω = 300 rad/s,
    U_tip = 120 m/s, s = 0.05, d0 = 0.6, k = 0.1, δ = 0.012."""

    weight: float = 20.0
    air_density: float = 1.225
    rotor_radius: float = 0.4
    disc_area: float = 0.503
    blade_speed: float = 300.0
    tip_speed: float = 120.0
    solidity: float = 0.05
    fuselage_drag_ratio: float = 0.6
    induced_correction: float = 0.1
    profile_drag: float = 0.012

    @property
    def p0(self) -> float:
        """Blade profile power in hover, P0 = (δ/8) ρ s A Ω³ R³ (≈ 79.86 W)."""
        return self.profile_drag / 8 * self.air_density * self.solidity * self.disc_area * self.blade_speed**3 * self.rotor_radius**3

    @property
    def pi(self) -> float:
        """Induced power in hover, P_i = (1 + k) W^1.5 / √(2 ρ A) (≈ 88.63 W)."""
        return (1 + self.induced_correction) * self.weight**1.5 / np.sqrt(2 * self.air_density * self.disc_area)

    @property
    def v0(self) -> float:
        """Mean rotor induced velocity in hover, v0 = √(W / (2 ρ A)) (≈ 4.03 m/s)."""
        return np.sqrt(self.weight / (2 * self.air_density * self.disc_area))

    def power(self, horizontal_speed: np.ndarray) -> np.ndarray:
        """P(V) = P0 (1 + 3V²/U_tip²) + P_i (√(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½ + ½ d0 ρ s A V³."""
        v = horizontal_speed
        blade = self.p0 * (1 + 3 * v**2 / self.tip_speed**2)
        induced = self.pi * np.sqrt(np.sqrt(1 + v**4 / (4 * self.v0**4)) - v**2 / (2 * self.v0**2))
        parasite = 0.5 * self.fuselage_drag_ratio * self.air_density * self.solidity * self.disc_area * v**3
        return blade + induced + parasite


@dataclass(frozen=True)
class FixedWing:
    """Fixed-wing power (Zeng & Zhang, IEEE TWC 16(6), 2017):
    P = c1‖v‖³ + (c2/‖v‖)(1 + (‖a‖² − (aᵀv)²/‖v‖²)/g²), c1 = 9.26e-4, c2 = 2250."""

    c1: float = 9.26e-4
    c2: float = 2250.0

    def power(self, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        speed = np.maximum(np.linalg.norm(v, axis=-1), 1e-3)
        av = (a * v).sum(axis=-1)
        lateral = np.maximum((a * a).sum(axis=-1) - av**2 / speed**2, 0.0)
        return self.c1 * speed**3 + self.c2 / speed * (1 + lateral / G**2)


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
        d = np.mod(d + np.pi, 2 * np.pi) - np.pi
    d = np.abs(d)
    return float(d.sum()), float(d.max()), int((d > threshold).sum())


def energy(velocities: np.ndarray, dt: float, kind: str = "rotary", rotary: RotaryWing = RotaryWing(),
           fixed: FixedWing = FixedWing()) -> float:
    """E = ∫ P dt (seed 003 eq. 20), rectangle rule over the valid steps.

    Rotary wing: P(V_h) of Zeng et al. 2019 plus, since it ignores them (our addition), the
    positive parts of the kinetic-energy rate m·v·a and the climb power W·v_z.  Fixed wing: the
    Zeng & Zhang 2017 model, which includes acceleration.
    """
    v = velocities[~np.isnan(velocities).any(axis=1)]
    if len(v) < 2:
        return 0.0
    a = np.diff(v, axis=0) / dt
    v_mid = 0.5 * (v[1:] + v[:-1])
    if kind == "fixed_wing":
        return float(fixed.power(v_mid, a).sum() * dt)
    mass = rotary.weight / G
    horizontal = np.linalg.norm(v_mid[:, :2], axis=1)
    p = rotary.power(horizontal)
    p = p + np.maximum(mass * (v_mid * a).sum(axis=1), 0.0) + np.maximum(rotary.weight * v_mid[:, 2], 0.0)
    return float(p.sum() * dt)


@dataclass(frozen=True)
class AgentMetrics:
    agent: str
    success: bool
    event: str | None
    path_length: float
    steps: int
    time_to_goal: float
    min_separation: float
    min_clearance: float
    energy: float
    heading_change: float
    heading_change_max: float
    heading_changes: int
    climb_change: float
    climb_change_max: float
    climb_changes: int
    rmse: float
    max_deviation: float
    maneuvering: bool


@dataclass(frozen=True)
class EpisodeMetrics:
    """One row of episodes.csv (timings: ``act_time`` per step and ``wall_time``, s)."""

    success: bool
    collisions: int
    collisions_obstacle: int
    collisions_uav: int
    out_of_bounds: int
    path_length: float
    steps: int
    time_to_goal: float
    min_separation: float
    min_clearance: float
    energy: float
    heading_change: float
    heading_change_max: float
    heading_changes: int
    climb_change: float
    rmse: float
    maneuvering_agents: int
    act_time: float
    wall_time: float

    def row(self) -> dict[str, Any]:
        return asdict(self)


def agent_metrics(ep: Episode, i: int, angle_threshold: float = np.deg2rad(1.0)) -> AgentMetrics:
    name = ep.agents[i]
    pos = ep.positions[:, i]
    event = ep.events[name]
    steps = ep.end_step.get(name, ep.steps)
    success = event == "goal"
    h = angle_changes(ep.headings[:, i], angle_threshold)
    g = angle_changes(ep.gammas[:, i], angle_threshold, wrap=False)
    dev = max_lateral_deviation(pos, ep.starts[i], ep.goals[i])
    return AgentMetrics(
        agent=name,
        success=success,
        event=event,
        path_length=path_length(pos),
        steps=steps,
        time_to_goal=steps * ep.dt if success else float("nan"),
        min_separation=float(ep.min_separation_agent[i]),
        min_clearance=float(ep.min_clearance_agent[i]),
        energy=energy(ep.velocities[:, i], ep.dt, ep.uav_kind),
        heading_change=h[0],
        heading_change_max=h[1],
        heading_changes=h[2],
        climb_change=g[0],
        climb_change_max=g[1],
        climb_changes=g[2],
        rmse=rmse_to_line(pos, ep.starts[i], ep.goals[i]),
        max_deviation=dev,
        maneuvering=dev > ep.safe_distance,
    )


def episode_metrics(ep: Episode, angle_threshold: float = np.deg2rad(1.0)) -> EpisodeMetrics:
    """Aggregate over agents: success = all agents; lengths, energies and angle changes are
    per-agent means; separations and clearances are minima; steps the longest."""
    per = [agent_metrics(ep, i, angle_threshold) for i in range(len(ep.agents))]
    events = [m.event for m in per]
    times = [m.time_to_goal for m in per]
    return EpisodeMetrics(
        success=all(m.success for m in per),
        collisions=sum(e in ("obstacle", "uav", "out_of_bounds") for e in events),
        collisions_obstacle=events.count("obstacle"),
        collisions_uav=events.count("uav"),
        out_of_bounds=events.count("out_of_bounds"),
        path_length=float(np.mean([m.path_length for m in per])),
        steps=max(m.steps for m in per),
        time_to_goal=float(np.max(times)) if all(np.isfinite(times)) else float("nan"),
        min_separation=min(m.min_separation for m in per),
        min_clearance=min(m.min_clearance for m in per),
        energy=float(np.mean([m.energy for m in per])),
        heading_change=float(np.mean([m.heading_change for m in per])),
        heading_change_max=max(m.heading_change_max for m in per),
        heading_changes=int(sum(m.heading_changes for m in per)),
        climb_change=float(np.mean([m.climb_change for m in per])),
        rmse=float(np.mean([m.rmse for m in per])),
        maneuvering_agents=sum(m.maneuvering for m in per),
        act_time=ep.act_time,
        wall_time=ep.wall_time,
    )
