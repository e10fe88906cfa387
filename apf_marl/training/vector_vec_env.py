"""A Stable-Baselines3 ``VecEnv`` over :func:`apf_marl.vector_env`: one slot per (env, UAV).

The bookkeeping is :class:`~apf_marl.training.vec_env.SwarmVecEnv`'s, slot for slot (a slot whose
agent ends reports ``done`` at that step with ``terminal_observation``,
``TimeLimit.truncated`` and ``episode``; it is padding until its env resets, and the padding
segment ends with ``done`` when it does), and so are the reset seeds
(:func:`~apf_marl.training.splits.train_seed`): both adapters feed PPO the same transitions
(``tests/test_vector.py``).  The envs step in one compiled call
(:mod:`apf_marl.environment.compiled_vector`), so throughput rises with ``num_envs``.

Residual RL (``residual="negotiated_apf"``): the policy's action is a residual r ∈ [−1, 1]³, the
env flies ``residual_command(base, r, α)`` with the base controller over the whole batch
(:func:`apf_marl.controllers.make_vector`), and the observation carries the base command — what
:class:`~apf_marl.training.residual.ResidualEnv` does for one env.
"""

from __future__ import annotations

import time
from typing import Any, Mapping, Sequence

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvStepReturn

from apf_marl.training.centralised import CriticView
from apf_marl.training.closing import ClosingCharge
from apf_marl.training.energy import EnergyCharge
from apf_marl.training.features import CLIP, PolicyFeatures
from apf_marl.training.geodesic import PROGRESS_REWARDS, GeodesicProgress
from apf_marl.training.residual import (
    ResidualGate, channel_mask, checked_charge, checked_speed, residual_command, residual_cost,
)
from apf_marl.training.splits import train_seed

__all__ = ["VectorSwarmVecEnv"]


class VectorSwarmVecEnv(VecEnv):
    """``num_envs`` worlds of ``scenario`` as one SB3 VecEnv of ``num_envs × n_agents`` slots.

    ``features``: feed :class:`PolicyFeatures` rather than the raw observation; the policy outputs
    the 3 command slots [v, ω, μ] (message slots are sent as 0, or as the base controller's for
    residual RL); ``feature_switches``: the features' optional blocks
    (:meth:`TrainConfig.feature_switches`, e.g. ``{"bounds": True}``); ``progress``: the
    progress reward, ``euclidean`` (the env's own), ``geodesic`` (around the obstacles) or
    ``geodesic_climb`` (around them at a bounded climb angle; :mod:`apf_marl.training.geodesic`);
    ``progress_margin``: the clearance the geodesic paths keep (None: L_safe);
    ``centralised_critic``: append :class:`~apf_marl.training.centralised.CriticView`'s block
    (every other UAV, undelayed) to each slot's inputs, for a critic that reads it (``actor_size``
    values come first); ``closing_weight`` (< 0 turns it on), ``closing_horizon`` (s) and
    ``closing_distance`` (m; None: L_safe): add :class:`~apf_marl.training.closing.ClosingCharge`
    for a predicted closest approach to another UAV; ``residual_charge`` (≤ 0; residual RL only):
    a reward of ``residual_charge · Σ|r|`` per step (:func:`~apf_marl.training.residual.residual_cost`);
    ``residual_speed``: how residual RL corrects the speed slot (``additive`` or ``relative``,
    :func:`~apf_marl.training.residual.residual_command`); ``energy_weight`` (≤ 0 per kJ; 0: off):
    add :class:`~apf_marl.training.energy.EnergyCharge` for each step's propulsion energy;
    ``overrides`` patch the scenario.
    """

    def __init__(self, scenario: Any, num_envs: int, seed: int | None = None, features: bool = True,
                 residual: str | None = None, alpha: float = 0.5, gate: tuple[float, float] | None = None,
                 residual_channels: Sequence[str] | None = None, residual_charge: float = 0.0,
                 feature_switches: Mapping[str, Any] | None = None, progress: str = "euclidean",
                 progress_margin: float | None = None, centralised_critic: bool = False,
                 closing_weight: float = 0.0, closing_horizon: float = 5.0, closing_distance: float | None = None,
                 energy_weight: float = 0.0, residual_speed: str = "additive", **overrides: Any) -> None:
        import apf_marl
        from apf_marl import controllers

        self._base_seed = int(np.random.SeedSequence().generate_state(1)[0]) if seed is None else int(seed)
        self.vec = apf_marl.vector_env(scenario, num_envs=num_envs,
                                       autoreset_seed=lambda b, k: train_seed(self._base_seed, b, k), **overrides)
        if residual is not None and not (isinstance(alpha, (int, float)) and 0.0 < float(alpha) <= 2.0):
            raise ValueError(f"alpha must be a number in (0, 2], got {alpha!r}")
        self.base = controllers.make_vector(residual, self.vec) if residual is not None else None
        self.alpha = float(alpha)
        self.mask = channel_mask(residual_channels)
        self.residual_speed = checked_speed(residual_speed, "residual_speed")
        """How residual RL corrects the speed slot (:func:`~apf_marl.training.residual.residual_command`)."""
        if residual_speed != "additive" and residual is None:
            raise ValueError("residual_speed applies to residual RL only (set residual to a base controller)")
        self.residual_charge = checked_charge(residual_charge, "residual_charge")
        if self.residual_charge and residual is None:
            raise ValueError("residual_charge applies to residual RL only (set residual to a base controller)")
        """Residual RL's charge·Σ|r| per step (:func:`~apf_marl.training.residual.residual_cost`); 0: off."""
        self.gate = ResidualGate.of(self.vec.layout, self.vec.scenario, gate) if self.base is not None else None
        """:class:`ResidualGate` of residual RL's ``gate`` = (inner, outer) metres, or None."""
        self._gates: np.ndarray | None = None
        if progress not in PROGRESS_REWARDS:
            raise ValueError(f"progress: {progress!r}; allowed: {', '.join(PROGRESS_REWARDS)}")
        if progress_margin is not None and progress == "euclidean":
            raise ValueError("progress_margin applies to a geodesic progress only")
        self.progress = (GeodesicProgress(self.vec, climb_limited=progress == "geodesic_climb", margin=progress_margin)
                         if progress != "euclidean" else None)
        """The reward correction of a geodesic ``progress`` (:mod:`apf_marl.training.geodesic`), or None."""
        self.n_agents = self.vec.n_agents
        self.agent_names = self.vec.possible_agents
        extra = 3 if self.base is not None else 0
        self.raw_size = self.vec.layout.size
        self.features = PolicyFeatures(self.vec.layout, self.vec.scenario, extra=extra,
                                       **(feature_switches or {})) if features else None
        if centralised_critic and self.features is None:
            raise ValueError("centralised_critic needs features=True")
        u = self.vec.scenario.uav
        self.critic_view = (CriticView(self.n_agents, u.sensing_range, u.speed[1]) if centralised_critic
                            else None)
        """The centralised critic's block appended to every slot's inputs, or None."""
        self.closing = (ClosingCharge(closing_weight, closing_horizon,
                                      u.safe_distance if closing_distance is None else closing_distance)
                        if closing_weight != 0.0 else None)
        """The charge for a predicted closest approach to another UAV (a reward term), or None."""
        self.energy = (EnergyCharge(energy_weight, self.vec.scenario.dt, u.kind) if energy_weight != 0.0 else None)
        """The charge for each step's propulsion energy (a reward term), or None."""
        if self.features is not None:
            self.actor_size = self.features.size
            """The values the actor reads: the first of each slot's inputs."""
            critic_size = self.critic_view.size if self.critic_view is not None else 0
            obs_space = spaces.Box(-CLIP, CLIP, (self.actor_size + critic_size,), dtype=np.float32)
        else:
            single = self.vec.single_observation_space
            low = np.concatenate([single.low[0], -np.ones(extra, dtype=np.float32)])
            high = np.concatenate([single.high[0], np.ones(extra, dtype=np.float32)])
            obs_space = spaces.Box(low, high, dtype=np.float32)
            self.actor_size = obs_space.shape[0]
        self.action_width = self.vec.single_action_space.shape[-1]
        super().__init__(num_envs * self.n_agents, obs_space, spaces.Box(-1.0, 1.0, (3,), dtype=np.float32))
        self.render_mode = None
        self._return = np.zeros(self.num_envs)
        self._length = np.zeros(self.num_envs, dtype=np.int64)
        self._t0 = time.perf_counter()
        self._actions: np.ndarray | None = None
        self._base_actions = np.zeros(self.vec.action_space.shape, dtype=np.float32)
        self._alive = np.zeros((num_envs, self.n_agents), dtype=bool)

    # -- helpers ----------------------------------------------------------------------------------
    def _inputs(self, obs: np.ndarray, base: np.ndarray | None) -> np.ndarray:
        """``(B, N, D)`` env observations, with the base command ``(B, N, 3)`` appended for residual
        RL, → ``(B·N, size)`` policy inputs."""
        if self.base is not None:
            obs = np.concatenate([obs, base], axis=-1)
        flat = obs.reshape(obs.shape[0] * obs.shape[1], -1)
        return self.features(flat) if self.features is not None else flat.astype(np.float32)

    def _critic_block(self, alive: np.ndarray) -> np.ndarray | None:
        """The centralised critic's block of every slot in the worlds as they are now, or None."""
        if self.critic_view is None:
            return None
        return self.critic_view([e.world for e in self.vec.envs], alive)

    def _encode(self, obs: np.ndarray, alive: np.ndarray, critic: np.ndarray | None) -> np.ndarray:
        """The policy inputs of the live slots (0 elsewhere), the base controller acting on them;
        ``critic``: the centralised critic's block appended to them (:meth:`_critic_block`), or None."""
        base = None
        if self.base is not None:
            self._base_actions = self.base.act(obs, alive)
            base = self._base_actions[..., :3]
            if self.gate is not None:
                self._gates = self.gate(obs)
        out = self._inputs(obs, base)
        if critic is not None:
            out = np.concatenate([out, critic], axis=1)
        out[~alive.reshape(-1)] = 0.0
        return out

    # -- VecEnv -----------------------------------------------------------------------------------
    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        """Reseed: the next reset of sub-env e draws ``train_seed(seed, e, 0)``, and so on."""
        if seed is not None:
            self._base_seed = int(seed)
        return [self._base_seed] * self.num_envs

    def reset(self) -> np.ndarray:
        obs, info = self.vec.reset(seed=[train_seed(self._base_seed, b, 0) for b in range(self.vec.num_envs)])
        if self.base is not None:
            self.base.reset(seeds=self.vec.reset_seeds)
        self._alive = info["alive"]
        if self.progress is not None:
            self.progress.start(np.arange(self.vec.num_envs))
        self._return[:] = 0.0
        self._length[:] = 0
        self.reset_infos = [{} for _ in range(self.num_envs)]
        return self._encode(obs, self._alive, self._critic_block(self._alive))

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self) -> VecEnvStepReturn:
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async()")
        b, n = self._alive.shape
        residual = self._actions.reshape(b, n, 3).astype(np.float32)
        if not np.isfinite(residual).all():
            bad = np.flatnonzero(~np.isfinite(residual.reshape(b * n, 3)).all(axis=1)).tolist()
            raise ValueError(f"non-finite actions in slots {bad}")
        if self.base is not None:
            applied = residual_command(self._base_actions, residual, self.alpha, self._gates, self.mask,
                                       self.residual_speed)
        else:
            applied = np.zeros((b, n, self.action_width), dtype=np.float32)
            applied[..., :3] = residual
        was_alive = self._alive
        v_before = self.energy.velocities([e.world for e in self.vec.envs]) if self.energy is not None else None
        obs, rew, term, trunc, info = self.vec.step(applied)
        reset_envs = info["_final_obs"]
        if self.base is not None:
            for e in np.flatnonzero(reset_envs).tolist():
                self.base.reset(env=e, seeds=self.vec.reset_seeds[e])
        self._alive = info["alive"]
        ended = (term | trunc).reshape(-1)
        flat_was = was_alive.reshape(-1)
        if self.progress is not None:
            rew = rew + self.progress.correction(was_alive & self._alive & ~reset_envs[:, None], reset_envs)
        if self.residual_charge:
            rew = rew + residual_cost(residual, self.residual_charge, self.mask)
        if self.closing is not None:
            # the UAVs of an episode that still fly after the step (an env that reset holds a new one)
            rew = rew + self.closing([e.world for e in self.vec.envs], self._alive & ~reset_envs[:, None])
        if self.energy is not None:
            # the steps of UAVs that fly before and after them (an env that reset holds a new episode)
            v_after = self.energy.velocities([e.world for e in self.vec.envs])
            rew = rew + self.energy(v_before, v_after, was_alive & self._alive & ~reset_envs[:, None])
        rewards = np.where(flat_was, rew.reshape(-1), 0.0).astype(np.float32)
        self._return += rewards
        self._length += flat_was
        # the terminal observations of the slots that ended, encoded (base command of that observation)
        last = np.where(reset_envs[:, None, None], info["final_obs"], obs)
        # a finished agent's terminal observation carries no base command (ResidualEnv's zeros)
        terminal = self._inputs(last, np.zeros(last.shape[:2] + (3,), dtype=np.float32)) if ended.any() else None
        critic = self._critic_block(self._alive)
        if critic is not None and terminal is not None:
            # an env that reset has no UAV of that episode left flying: its block is all zeros
            terminal = np.concatenate([terminal, np.where(np.repeat(reset_envs, n)[:, None], 0.0, critic)], axis=1)
        policy_obs = self._encode(obs, self._alive, critic)
        dones = ended | (np.repeat(reset_envs, n) & ~flat_was)
        infos: list[dict[str, Any]] = []
        goal = info["goal_reached"].reshape(-1)
        for j in range(self.num_envs):
            if flat_was[j]:
                slot_info = {"event_code": int(info["event_code"].flat[j]), "goal_reached": bool(goal[j]),
                             "distance_to_goal": float(info["distance_to_goal"].flat[j]),
                             "min_separation": float(info["min_separation"].flat[j])}
                if ended[j]:
                    slot_info["terminal_observation"] = terminal[j]
                    slot_info["TimeLimit.truncated"] = bool(trunc.flat[j] and not term.flat[j])
                    slot_info["is_success"] = bool(goal[j])
                    slot_info["episode"] = {"r": float(self._return[j]), "l": int(self._length[j]),
                                            "t": round(time.perf_counter() - self._t0, 6)}
                    self._return[j], self._length[j] = 0.0, 0
            elif dones[j]:
                slot_info = {"padding": True, "terminal_observation": np.zeros(self.observation_space.shape,
                                                                               dtype=np.float32),
                             "TimeLimit.truncated": False}
            else:
                slot_info = {"padding": True}
            infos.append(slot_info)
        self._actions = None
        return policy_obs, rewards, dones, infos

    def close(self) -> None:
        self.vec.close()

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self.vec.envs[i // self.n_agents], attr_name) for i in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        for i in self._get_indices(indices):
            setattr(self.vec.envs[i // self.n_agents], attr_name, value)

    def env_method(self, method_name: str, *method_args: Any, indices: Any = None, **method_kwargs: Any) -> list[Any]:
        return [getattr(self.vec.envs[i // self.n_agents], method_name)(*method_args, **method_kwargs)
                for i in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [None] * self.num_envs
