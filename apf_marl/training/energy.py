"""A training charge for the propulsion energy of each step (a project addition).

The env's rewards pay progress toward the goal and never see the battery, so a policy has no
reason to fly at any speed but the fastest. This charge bills each UAV, per step, ``weight`` (≤ 0)
per kJ of the energy the ``energy`` metric counts for that step
(:func:`apf_marl.world.power.propulsion_power` · dt, the scenario's UAV kind): the metric and the
reward are the same integral.

How to read a weight: with a discount of 0.99 a mission is long against the horizon, so PPO
values a speed by the reward of a step, w_p·v/v_max + weight·P(v)·dt/1000 on a straight leg
(w_p the progress weight). That is highest where P'(v) = 1000·w_p / (v_max·dt·|weight|). The
speed with the least energy per metre, v*, is where P'(v*) = P(v*)/v* = e*; the weight that puts
the best step there, ``range_weight``, is −1000·w_p / (v_max·dt·e*), and with it a straight step
at v* earns nothing net: a metre of progress pays exactly what flying it costs at best.

Training only, like the closing charge: it changes the reward, never the policy's inputs or any
evaluation. It reads the worlds' true velocities.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from apf_marl.world.power import FixedWing, RotaryWing, propulsion_power

__all__ = ["EnergyCharge", "range_speed", "range_weight"]


def range_speed(v_max: float, kind: str = "rotary") -> tuple[float, float]:
    """(v*, e*): the level speed in (0, ``v_max``] with the least propulsion energy per metre, m/s,
    and that energy, J/m (a 1 cm/s grid of :func:`~apf_marl.world.power.propulsion_power`)."""
    speeds = np.arange(1, int(round(v_max * 100)) + 1) / 100.0
    v = np.zeros((speeds.size, 3))
    v[:, 0] = speeds
    per_metre = propulsion_power(v, v, 1.0, kind) / speeds
    best = int(np.argmin(per_metre))
    return float(speeds[best]), float(per_metre[best])


def range_weight(progress_weight: float, v_max: float, dt: float, kind: str = "rotary") -> float:
    """The ``energy_reward`` (per kJ) at which a policy that reads one step ahead flies level legs
    at the speed of least energy per metre (module doc): −1000·w_p / (v_max·dt·e*)."""
    return -1000.0 * progress_weight / (v_max * dt * range_speed(v_max, kind)[1])


class EnergyCharge:
    """The per-step charge of each UAV for its propulsion energy (module doc).

    ``weight`` ≤ 0 per kJ; ``dt`` the step, s; ``kind`` the UAV kind (``rotary`` or ``fixed_wing``)."""

    def __init__(self, weight: float, dt: float, kind: str = "rotary") -> None:
        if isinstance(weight, bool) or not (isinstance(weight, (int, float)) and weight <= 0.0):
            raise ValueError(f"energy weight must be a number ≤ 0 (a charge per kJ), got {weight!r}")
        if kind not in ("rotary", "fixed_wing"):
            raise ValueError(f"UAV kind {kind!r}; allowed: rotary, fixed_wing")
        self.weight, self.dt, self.kind = float(weight), float(dt), kind
        self._rotary, self._fixed = RotaryWing(), FixedWing()

    def __call__(self, v_before: np.ndarray, v_after: np.ndarray, charged: np.ndarray) -> np.ndarray:
        """``(B, N)`` rewards: ``weight`` · the step's energy in kJ where ``charged`` ``(B, N)``, else 0;
        ``v_before`` and ``v_after`` ``(B, N, 3)``, each UAV's velocity before and after the step."""
        power = propulsion_power(v_before, v_after, self.dt, self.kind, self._rotary, self._fixed)
        return np.where(charged, self.weight * power * self.dt / 1000.0, 0.0)

    @staticmethod
    def velocities(worlds: Sequence[Any]) -> np.ndarray:
        """``(B, N, 3)``: every world's UAV velocities, copied."""
        return np.stack([np.array(w.velocity, dtype=float) for w in worlds])
