"""UAV point-mass kinematics of seed 000 §1, integrated exactly over each step.

State per UAV: position ξ (m), airspeed v (m/s), heading φ (rad, from +x counter-clockwise) and
flight-path angle γ (rad, positive up).  Controls ζ = [v, ω, μ] with ω = φ̇ and μ = γ̇:

    ξ̇ = v (cos γ cos φ, cos γ sin φ, sin γ) + w        (seed 000 eq. 1, plus wind w)

Over one step the commanded ω and μ are held constant, so φ and γ are linear in time and the
displacement has a closed form (product-to-sum of the cosines).  A constant turn therefore traces
its circle exactly, whatever dt.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from apf_marl import _jit, _libm
from apf_marl._fast import clip, stack_last
from apf_marl.world import compiled
from apf_marl.world.angles import wrap_angle

__all__ = ["UavLimits", "command_from_action", "integrate"]


@dataclass(frozen=True)
class UavLimits:
    """Bounds of one UAV type (seed 000 §1: v ∈ [v_min, v_max], ω ∈ [ω_min, ω_max], μ ∈ [μ_min, μ_max])."""

    speed: tuple[float, float]
    turn_rate: tuple[float, float]
    climb_rate: tuple[float, float]
    flight_path_angle: tuple[float, float]
    max_acceleration: float | None = None
    max_lateral_acceleration: float | None = None
    """A coordinated turn's limit g·tan(φ_max), m/s² (fixed wing): |ω| ≤ this / v, so the turn
    radius v/|ω| is never below R_min = v² / (g tan φ_max).  None: no limit (rotary)."""
    max_bank_rate: float | None = None
    """How fast a fixed wing's bank angle φ_b (tan φ_b = ω v / g) may change, rad/s: over a step
    it moves at most this · dt, and ω is held to g tan(φ_b ± rate · dt) / v.  None: at once."""

    def __post_init__(self) -> None:
        low = np.array([self.speed[0], self.turn_rate[0], self.climb_rate[0]])
        high = np.array([self.speed[1], self.turn_rate[1], self.climb_rate[1]])
        low.flags.writeable = high.flags.writeable = False
        object.__setattr__(self, "_low", low)
        object.__setattr__(self, "_high", high)
        object.__setattr__(self, "_kernel", compiled.FlightLimits(low, high, *self.kernel_bounds()))

    def low(self) -> np.ndarray:
        """[v_min, ω_min, μ_min] (read-only)."""
        return self._low

    def high(self) -> np.ndarray:
        """[v_max, ω_max, μ_max] (read-only)."""
        return self._high

    def kernel_bounds(self) -> tuple[float, float, float, float, float]:
        """``(max_acceleration, γ_min, γ_max, max_lateral_acceleration, max_bank_rate)`` as the
        compiled kernels take them (−1: no limit)."""
        a_max = -1.0 if self.max_acceleration is None else float(self.max_acceleration)
        lateral = -1.0 if self.max_lateral_acceleration is None else float(self.max_lateral_acceleration)
        rate = -1.0 if self.max_bank_rate is None else float(self.max_bank_rate)
        return a_max, float(self.flight_path_angle[0]), float(self.flight_path_angle[1]), lateral, rate

    def kernel(self) -> compiled.FlightLimits:
        """These limits as the compiled step takes them (built once: the limits are frozen)."""
        return self._kernel


def command_from_action(action: np.ndarray, limits: UavLimits) -> np.ndarray:
    """Map normalised actions ``(N, 3)`` in [-1, 1] linearly onto ζ = [v, ω, μ] in its bounds.

    −1 gives the lower bound and +1 the upper one; values outside [-1, 1] are clipped first.
    """
    low, high = limits.low(), limits.high()
    return low + (clip(action, -1.0, 1.0) + 1.0) * (0.5 * (high - low))


def integrate(
    position: np.ndarray,
    speed: np.ndarray,
    heading: np.ndarray,
    gamma: np.ndarray,
    command: np.ndarray,
    limits: UavLimits,
    wind: np.ndarray,
    dt: float,
    bank: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Advance the UAV states by one step under ζ = ``command (N, 3)`` (already within bounds).

    Speed: the commanded v is reached at once, or approached at ``max_acceleration`` if set (the
    step then flies at the mean of the old and new speed).  Flight-path angle: γ moves at μ but
    stops at its bounds; the step then uses the effective rate that lands γ on the bound.
    Heading: with ``max_lateral_acceleration`` (fixed wing) the turn rate is held to
    |ω| ≤ a_lat / v at the step's mean speed v, and with ``max_bank_rate`` also to
    g tan(φ_b ± rate · dt) / v about the bank ``bank (N,)`` it flew the last step with (0: wings
    level).  ``wind`` is one wind for all ``(3,)`` or each UAV's ``(N, 3)``, held over the step.
    Returns the new ``(position, speed, heading, gamma, bank)``.
    """
    wind = np.ascontiguousarray(np.broadcast_to(np.asarray(wind, dtype=float), position.shape))
    bank = np.zeros(position.shape[0]) if bank is None else np.asarray(bank, dtype=float)
    if _jit.ENABLED:
        return compiled.integrate(position, speed, heading, gamma, command, *limits.kernel_bounds(), wind, dt, bank)
    g_lo, g_hi = limits.flight_path_angle
    v_cmd, omega, mu = command[:, 0], command[:, 1], command[:, 2]
    if limits.max_acceleration is None:
        v_new = v_mean = v_cmd
    else:
        dv = clip(v_cmd - speed, -limits.max_acceleration * dt, limits.max_acceleration * dt)
        v_new = speed + dv
        v_mean = speed + 0.5 * dv
    bank_new = bank.copy()
    if limits.max_lateral_acceleration is not None:  # coordinated turn: |ω| ≤ g tan φ_max / v
        v_turn = np.maximum(v_mean, 1e-9)
        limit = limits.max_lateral_acceleration / v_turn
        omega = clip(omega, -limit, limit)
        g = compiled.GRAVITY
        if limits.max_bank_rate is not None:  # the bank moves at most rate·dt (C-library tan/atan2: _libm)
            bank_max = math.atan2(limits.max_lateral_acceleration, g)
            lo = np.maximum(bank - limits.max_bank_rate * dt, -bank_max)
            hi = np.minimum(bank + limits.max_bank_rate * dt, bank_max)
            tan_lo = np.array([math.tan(x) for x in lo.tolist()])
            tan_hi = np.array([math.tan(x) for x in hi.tolist()])
            omega = np.minimum(np.maximum(omega, g * tan_lo / v_turn), g * tan_hi / v_turn)
        bank_new = _libm.arctan2(omega * v_turn, np.full_like(omega, g))
    gamma_new = clip(gamma + mu * dt, g_lo, g_hi)
    mu_eff = (gamma_new - gamma) / dt
    # cos γ cos φ = ½[cos(φ+γ) + cos(φ−γ)],  cos γ sin φ = ½[sin(φ+γ) + sin(φ−γ)], and
    # ∫₀^dt cos(a + b t) dt = dt · sinc(b dt / 2) · cos(a + b dt / 2)  (same for sin).
    angle0 = np.empty((3,) + heading.shape)  # filled in place: cheaper than np.stack
    angle0[0], angle0[1], angle0[2] = heading + gamma, heading - gamma, gamma
    half = np.empty_like(angle0)
    half[0], half[1], half[2] = omega + mu_eff, omega - mu_eff, mu_eff
    half *= 0.5 * dt
    small = np.abs(half) < 1e-6
    sinc = np.where(small, 1.0 - half * half / 6.0, np.sin(half) / np.where(small, 1.0, half))
    mid = angle0 + half
    c, s = sinc * np.cos(mid), sinc * np.sin(mid)
    scale = v_mean * dt
    displacement = stack_last(0.5 * scale * (c[0] + c[1]), 0.5 * scale * (s[0] + s[1]), scale * s[2])
    displacement += wind * dt
    heading_new = wrap_angle(heading + omega * dt)
    return position + displacement, v_new, heading_new, gamma_new, bank_new
