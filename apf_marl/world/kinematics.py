"""UAV point-mass kinematics of seed 000 §1, integrated exactly over each step.

State per UAV: position ξ (m), airspeed v (m/s), heading φ (rad, from +x counter-clockwise) and
flight-path angle γ (rad, positive up).  Controls ζ = [v, ω, μ] with ω = φ̇ and μ = γ̇:

    ξ̇ = v (cos γ cos φ, cos γ sin φ, sin γ) + w        (seed 000 eq. 1, plus wind w)

Over one step the commanded ω and μ are held constant, so φ and γ are linear in time and the
displacement has a closed form (product-to-sum of the cosines).  A constant turn therefore traces
its circle exactly, whatever dt.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["UavLimits", "command_from_action", "integrate"]


@dataclass(frozen=True)
class UavLimits:
    """Bounds of one UAV type (seed 000 §1: v ∈ [v_min, v_max], ω ∈ [ω_min, ω_max], μ ∈ [μ_min, μ_max])."""

    speed: tuple[float, float]
    turn_rate: tuple[float, float]
    climb_rate: tuple[float, float]
    flight_path_angle: tuple[float, float]
    max_acceleration: float | None = None

    def low(self) -> np.ndarray:
        return np.array([self.speed[0], self.turn_rate[0], self.climb_rate[0]])

    def high(self) -> np.ndarray:
        return np.array([self.speed[1], self.turn_rate[1], self.climb_rate[1]])


def command_from_action(action: np.ndarray, limits: UavLimits) -> np.ndarray:
    """Map normalised actions ``(N, 3)`` in [-1, 1] linearly onto ζ = [v, ω, μ] in its bounds.

    −1 gives the lower bound and +1 the upper one; values outside [-1, 1] are clipped first.
    """
    a = np.clip(action, -1.0, 1.0)
    low, high = limits.low(), limits.high()
    return low + (a + 1.0) * 0.5 * (high - low)


def _integral_cos(a: np.ndarray, b: np.ndarray, dt: float) -> np.ndarray:
    """∫₀^dt cos(a + b t) dt, stable as b → 0 (np.sinc(x) = sin(πx)/(πx))."""
    return dt * np.sinc(b * dt / (2 * np.pi)) * np.cos(a + b * dt / 2)


def _integral_sin(a: np.ndarray, b: np.ndarray, dt: float) -> np.ndarray:
    """∫₀^dt sin(a + b t) dt, stable as b → 0."""
    return dt * np.sinc(b * dt / (2 * np.pi)) * np.sin(a + b * dt / 2)


def integrate(
    position: np.ndarray,
    speed: np.ndarray,
    heading: np.ndarray,
    gamma: np.ndarray,
    command: np.ndarray,
    limits: UavLimits,
    wind: np.ndarray,
    dt: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Advance the UAV states by one step under ζ = ``command (N, 3)`` (already within bounds).

    Speed: the commanded v is reached at once, or approached at ``max_acceleration`` if set (the
    step then flies at the mean of the old and new speed).  Flight-path angle: γ moves at μ but
    stops at its bounds; the step then uses the effective rate that lands γ on the bound.
    Returns the new ``(position, speed, heading, gamma)``.
    """
    v_cmd, omega, mu = command[:, 0], command[:, 1], command[:, 2]
    if limits.max_acceleration is None:
        v_new = v_cmd
        v_mean = v_cmd
    else:
        dv = np.clip(v_cmd - speed, -limits.max_acceleration * dt, limits.max_acceleration * dt)
        v_new = speed + dv
        v_mean = speed + 0.5 * dv
    g_lo, g_hi = limits.flight_path_angle
    gamma_new = np.clip(gamma + mu * dt, g_lo, g_hi)
    mu_eff = (gamma_new - gamma) / dt
    # cos γ cos φ = ½[cos(φ+γ) + cos(φ−γ)],  cos γ sin φ = ½[sin(φ+γ) + sin(φ−γ)]
    sum0, sum_rate = heading + gamma, omega + mu_eff
    dif0, dif_rate = heading - gamma, omega - mu_eff
    dx = 0.5 * (_integral_cos(sum0, sum_rate, dt) + _integral_cos(dif0, dif_rate, dt))
    dy = 0.5 * (_integral_sin(sum0, sum_rate, dt) + _integral_sin(dif0, dif_rate, dt))
    dz = _integral_sin(gamma, mu_eff, dt)
    displacement = v_mean[:, None] * np.stack([dx, dy, dz], axis=1) + wind[None, :] * dt
    heading_new = np.mod(heading + omega * dt + np.pi, 2 * np.pi) - np.pi
    return position + displacement, v_new, heading_new, gamma_new
