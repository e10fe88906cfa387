"""Residual RL: a learned, bounded correction on top of a scripted controller's command.

:class:`ResidualEnv` wraps a ParallelEnv. Its action is a residual r ∈ [−1, 1]³ per agent; the
wrapped env receives ``residual_command(base, r, α)``: ``clip(base + α·r, −1, 1)`` on the three
command slots [v, ω, μ] and the base controller's own message slots untouched, so a negotiating
base keeps negotiating. The observation is the env's, with the base command (3 slots) appended.
With r = 0 the wrapped env flies exactly the base controller's trajectory (tests/test_training.py).

:class:`ResidualGate` (``residual_gate`` of a training config; off by default) scales α down near
obstacles, the field's bounds and other UAVs, so that close in the base controller flies alone.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from apf_marl.environment.observation import ObservationLayout, decode
from apf_marl.scenarios.spec import Scenario
from apf_marl.training.surface import bounds_clearance

__all__ = ["RESIDUAL_CHANNELS", "SPEED_CORRECTIONS", "ResidualEnv", "ResidualGate", "channel_mask", "checked_charge",
           "checked_speed", "residual_command", "residual_cost"]


RESIDUAL_CHANNELS = ("speed", "turn", "climb")
"""The command slots [v, ω, μ] a residual can correct, in order (``TrainConfig.residual_channels``)."""


def channel_mask(channels: Sequence[str] | None) -> np.ndarray | None:
    """The float32 mask over [v, ω, μ] of the named :data:`RESIDUAL_CHANNELS` (None: all of them)."""
    if channels is None:
        return None
    unknown = sorted(set(channels) - set(RESIDUAL_CHANNELS))
    if unknown or not channels:
        raise ValueError(f"residual channels {list(channels)!r}: choose one or more of {', '.join(RESIDUAL_CHANNELS)}")
    return np.array([c in channels for c in RESIDUAL_CHANNELS], dtype=np.float32)


def _corrected(residual: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
    """The residual clipped to [−1, 1], 0 on the slots ``mask`` leaves out."""
    r = np.clip(np.asarray(residual, dtype=np.float32), -1.0, 1.0)
    return r if mask is None else r * mask


def checked_charge(charge: Any, name: str = "charge") -> float:
    """``charge`` as a float, or ValueError naming ``name`` unless it is a number ≤ 0."""
    if isinstance(charge, bool) or not (isinstance(charge, (int, float)) and charge <= 0.0):
        raise ValueError(f"{name} must be a number <= 0, got {charge!r}")
    return float(charge)


SPEED_CORRECTIONS = ("additive", "relative")
"""How a residual corrects the speed slot (``TrainConfig.residual_speed``): ``additive``, as every
slot, or ``relative``, in proportion to the base's speed (:func:`residual_command`)."""


def checked_speed(speed: Any, name: str = "speed correction") -> str:
    """``speed`` if it is one of :data:`SPEED_CORRECTIONS`, else ValueError naming ``name`` and them."""
    if speed not in SPEED_CORRECTIONS:
        raise ValueError(f"{name} {speed!r}; allowed: {', '.join(SPEED_CORRECTIONS)}")
    return speed


def residual_command(base: np.ndarray, residual: np.ndarray, alpha: float,
                     gate: np.ndarray | None = None, mask: np.ndarray | None = None,
                     speed: str = "additive") -> np.ndarray:
    """``(…, 3 + m)`` base actions and ``(…, 3)`` residuals → actions: clip(base + α·g·r) on
    [v, ω, μ], with ``gate`` g ``(…)`` in [0, 1] (:class:`ResidualGate`; None: 1) and the slots
    ``mask`` leaves out (:func:`channel_mask`; None: none) flown as the base commands them.

    ``speed="relative"`` (a project addition) corrects the speed slot b in proportion to the
    speed above the lower bound instead, (b′ + 1) = (b + 1)·(1 + α·g·r), clipped: on a speed
    range [0, v_max], v′ = v·(1 + α·g·r). A base that slows to 1 m/s in a hard turn is then
    corrected by at most α·1 m/s, so a residual can never hold still a UAV its base keeps moving
    (an additive correction of −α·v_max/2 stops it, and a kinematic base commands the same again
    from the same state)."""
    checked_speed(speed)
    out = np.array(base, dtype=np.float32, copy=True)
    r = _corrected(residual, mask)
    scale = np.float32(alpha) if gate is None else (np.float32(alpha) * np.asarray(gate, dtype=np.float32))[..., None]
    step = scale * r
    corrected = out[..., :3] + step
    if speed == "relative":
        corrected[..., 0] = (out[..., 0] + 1.0) * (1.0 + step[..., 0]) - 1.0
    out[..., :3] = np.clip(corrected, -1.0, 1.0)
    return out


def residual_cost(residual: np.ndarray, weight: float, mask: np.ndarray | None = None) -> np.ndarray:
    """``(…, 3)`` residuals → ``(…)`` rewards ``weight · Σ|clip(r, −1, 1)|`` over the slots ``mask``
    keeps (:func:`channel_mask`; None: all three); ``weight`` ≤ 0 (``TrainConfig.residual_charge``).

    An L1 charge on the correction itself, the usual regulariser of residual policies: where the
    base is right, the cheapest residual is 0. It reads the policy's output, not the command it
    changes, so on a slot the bounds saturate (the base at full speed, which a positive speed
    correction cannot change) a correction still costs what it would cost anywhere else."""
    return (np.float32(weight) * np.abs(_corrected(residual, mask)).sum(axis=-1)).astype(np.float32)


class ResidualGate:
    """The share g ∈ [0, 1] of the residual's authority a UAV keeps, from its raw observation.

    c is the smallest of: each sensed obstacle's surface clearance, the distance to each wall, the
    floor and the ceiling of the field, and each heard neighbour's distance. g = 0 for c ≤
    ``inner``, 1 for c ≥ ``outer``, linear between. A project addition to residual RL (the
    residual policies of ``baselines/rl`` traded the L_safe margin for progress on every base):
    near anything it could hit, the correction fades out and the base controller flies alone.
    """

    def __init__(self, layout: ObservationLayout, low: np.ndarray, high: np.ndarray, inner: float,
                 outer: float) -> None:
        if not 0.0 <= inner < outer:
            raise ValueError(f"residual gate needs 0 <= inner < outer, got inner={inner}, outer={outer}")
        self.layout, self.inner, self.outer = layout, float(inner), float(outer)
        self.low, self.high = np.asarray(low, dtype=np.float64), np.asarray(high, dtype=np.float64)

    @classmethod
    def of(cls, layout: ObservationLayout, scenario: Scenario,
           gate: tuple[float, float] | None) -> "ResidualGate | None":
        """The gate of a run's ``gate`` = (inner, outer) on ``scenario``'s field, or None."""
        return None if gate is None else cls(layout, scenario.bounds.min, scenario.bounds.max, *gate)

    def clearance(self, obs: np.ndarray) -> np.ndarray:
        """``(…, D)`` raw observations → ``(…)`` metres to the nearest thing the UAV could hit."""
        f = decode(np.asarray(obs, dtype=np.float64)[..., :self.layout.size], self.layout)
        near = bounds_clearance(f["position"], self.low, self.high)
        if self.layout.n_obstacles:
            ob = f["obstacles"]
            near = np.minimum(near, np.where(ob["valid"], ob["clearance"], np.inf).min(axis=-1))
        if self.layout.n_neighbors:
            nb = f["neighbors"]
            distance = np.linalg.norm(nb["rel_position"], axis=-1)
            near = np.minimum(near, np.where(nb["valid"], distance, np.inf).min(axis=-1))
        return near

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """``(…, D)`` raw observations → ``(…)`` float32 gate values in [0, 1]."""
        share = (self.clearance(obs) - self.inner) / (self.outer - self.inner)
        return np.clip(share, 0.0, 1.0).astype(np.float32)


class ResidualEnv(ParallelEnv):
    """``env`` driven by ``base`` (a controller name or instance) plus an ``alpha``-scaled residual."""

    def __init__(self, env: Any, base: Any = "negotiated_apf", alpha: float = 0.5,
                 gate: tuple[float, float] | None = None, channels: Sequence[str] | None = None,
                 charge: float = 0.0, speed: str = "additive", **base_params: Any) -> None:
        from apf_marl import controllers

        if not (isinstance(alpha, (int, float)) and 0.0 < float(alpha) <= 2.0):
            raise ValueError(f"alpha must be a number in (0, 2], got {alpha!r}")
        self.env = env
        self.alpha = float(alpha)
        self.mask = channel_mask(channels)
        self.charge = checked_charge(charge)
        """Residual RL's ``residual_charge``: a reward of charge·Σ|r| per step (:func:`residual_cost`)."""
        self.speed = checked_speed(speed)
        """How the speed slot is corrected (:data:`SPEED_CORRECTIONS`, :func:`residual_command`)."""
        self.base = controllers.make(base, env, **base_params) if isinstance(base, str) else base
        self.metadata = getattr(env, "metadata", {})
        self.possible_agents = list(env.possible_agents)
        a0 = self.possible_agents[0]
        raw = env.observation_space(a0)
        low = np.concatenate([raw.low, -np.ones(3, dtype=np.float32)])
        high = np.concatenate([raw.high, np.ones(3, dtype=np.float32)])
        self._obs_space = spaces.Box(low, high, dtype=np.float32)
        self._act_space = spaces.Box(-1.0, 1.0, (3,), dtype=np.float32)
        self._base_actions: dict[str, np.ndarray] = {}
        self.gate = ResidualGate.of(env.layout, env.scenario, gate)
        """:class:`ResidualGate` of ``gate`` = (inner, outer) metres, or None (full authority)."""
        self._gates: dict[str, float] = {}

    def __getattr__(self, name: str) -> Any:  # scenario, layout, world, field_agents, ...
        if name == "env":
            raise AttributeError(name)
        return getattr(self.env, name)

    @property
    def agents(self) -> list[str]:  # type: ignore[override]
        return self.env.agents

    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    def action_space(self, agent: str) -> spaces.Box:
        return self._act_space

    def _augment(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        live = [a for a in self.env.agents if a in obs]
        self._base_actions = self.base.act({a: obs[a] for a in live}) if live else {}
        if self.gate is not None and live:
            self._gates = dict(zip(live, self.gate(np.stack([obs[a] for a in live])).tolist()))
        zero = np.zeros(3, dtype=np.float32)
        return {
            a: np.concatenate([o, self._base_actions[a][:3] if a in self._base_actions else zero]).astype(np.float32)
            for a, o in obs.items()
        }

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, infos = self.env.reset(seed=seed, options=options)
        self.base.reset(seed=seed)
        return self._augment(obs), infos

    def step(self, actions: dict[str, Any]):
        unknown = [a for a in actions if a not in self._base_actions]
        if unknown:
            raise ValueError(f"actions for unknown or finished agents {unknown}; live agents: {self.env.agents}")
        commands, charges = {}, {}
        for a, r in actions.items():
            r = np.asarray(r, dtype=np.float32)
            if r.shape != (3,) or not np.isfinite(r).all():
                raise ValueError(f"residual for {a!r} must be 3 finite numbers in [-1, 1], got {r!r}")
            commands[a] = residual_command(self._base_actions[a], r, self.alpha, self._gates.get(a), self.mask,
                                           self.speed)
            if self.charge:
                charges[a] = float(residual_cost(r, self.charge, self.mask))
        obs, rew, term, trunc, infos = self.env.step(commands)
        for a, c in charges.items():
            if a in rew:
                rew[a] = rew[a] + c
        for a, c in commands.items():
            if a in infos:
                infos[a]["base_action"] = self._base_actions[a]
                infos[a]["applied_action"] = c
        return self._augment(obs), rew, term, trunc, infos

    def render(self) -> Any:
        return self.env.render()

    def close(self) -> None:
        self.env.close()
