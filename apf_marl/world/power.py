"""Propulsion power of the UAV models: what the ``energy`` metric integrates and the training
energy charge bills (:func:`propulsion_power`), with the rotary-wing model of Zeng, Xu & Zhang
(2019) and the fixed-wing model of Zeng & Zhang (2017) at their published parameters."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["G", "FixedWing", "RotaryWing", "propulsion_power"]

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
        return (self.profile_drag / 8 * self.air_density * self.solidity * self.disc_area
                * self.blade_speed**3 * self.rotor_radius**3)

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


def propulsion_power(v_before: np.ndarray, v_after: np.ndarray, dt: float, kind: str = "rotary",
                     rotary: RotaryWing = RotaryWing(), fixed: FixedWing = FixedWing()) -> np.ndarray:
    """Mean propulsion power, W, over each interval from velocity ``v_before (…, 3)`` to ``v_after``
    ``dt`` seconds later — the integrand of :func:`energy` (seed 003 eq. 20), at the interval's
    mean velocity and constant acceleration.

    Rotary wing: P(V_h) of Zeng et al. 2019 plus, since it ignores them (our addition), the
    positive parts of the kinetic-energy rate m·v·a and the climb power W·v_z.  Fixed wing: the
    Zeng & Zhang 2017 model, which includes acceleration.
    """
    a = (v_after - v_before) / dt
    v_mid = 0.5 * (v_after + v_before)
    if kind == "fixed_wing":
        return fixed.power(v_mid, a)
    mass = rotary.weight / G
    horizontal = np.linalg.norm(v_mid[..., :2], axis=-1)
    return (rotary.power(horizontal) + np.maximum(mass * (v_mid * a).sum(axis=-1), 0.0)
            + np.maximum(rotary.weight * v_mid[..., 2], 0.0))
