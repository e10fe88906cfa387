"""Per-agent reward from one step's quantities, with the scenario's weights (docs/env.md)."""

from __future__ import annotations

import numpy as np

from apf_marl.scenarios.spec import RewardSpec
from apf_marl.world.angles import wrap_angle

__all__ = ["heading_turned", "overspeed_excess", "step_rewards"]


def heading_turned(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """|Δψ| of each UAV over a step, wrapped to [0, π] (the ``heading_change`` metric's step)."""
    return np.abs(wrap_angle(after - before))


def overspeed_excess(speed: np.ndarray, nearest: np.ndarray, safe_distance: float, turn_rate: float,
                     speed_max: float) -> np.ndarray:
    """max(0, v − ω_max·(d − L_safe)) / v_max of each UAV (0 with no obstacle, d = inf): the
    ``overspeed`` charge's quantity, the numpy twin of
    :func:`apf_marl.environment.compiled.overspeed` (the same operations, element by element)."""
    far = np.isinf(nearest)
    room = np.maximum(np.where(far, 0.0, nearest) - safe_distance, 0.0)
    return np.where(far, 0.0, np.maximum(speed - turn_rate * room, 0.0) / speed_max)


def step_rewards(
    weights: RewardSpec,
    progress: np.ndarray,
    reached: np.ndarray,
    failed: np.ndarray,
    separation_violation: np.ndarray,
    clearance_violation: np.ndarray,
    intrusion: np.ndarray,
    turn_climb_action: np.ndarray,
    turned: np.ndarray,
    overspeed: np.ndarray,
) -> np.ndarray:
    """r = w_p·progress + w_g·reached + w_c·failed + w_s·(UAV closer than the buffer)
    + w_o·(obstacle closer than the buffer) + w_i·(either closer than L_safe)
    + w_u·mean(a_ω², a_μ²) + w_t + w_h·|Δψ| + w_v·overspeed  (the buffer is L_safe unless
    ``rewards.buffer`` is set).

    ``progress`` is the reduction of the goal distance over the step in units of v_max·dt (1 at
    full speed straight at the goal); ``turn_climb_action (N, 2)`` the clipped normalised ω, μ;
    ``turned (N,)`` each UAV's heading change over the step, |Δψ| in radians; ``overspeed (N,)``
    :func:`overspeed_excess` of each UAV.
    """
    effort = np.square(turn_climb_action).sum(axis=1) / turn_climb_action.shape[1]  # the mean
    return (
        weights.progress * progress
        + weights.goal * reached
        + weights.collision * failed
        + weights.separation * separation_violation
        + weights.clearance * clearance_violation
        + weights.intrusion * intrusion
        + weights.control * effort
        + weights.time
        + weights.heading * turned
        + weights.overspeed * overspeed
    )
