"""A Stable-Baselines3 ``VecEnv`` over PettingZoo ParallelEnvs: one slot per UAV, shared policy.

Why not SuperSuit's ``pettingzoo_env_to_vec_env_v1`` + ``concat_vec_envs_v1``: in SuperSuit
3.11.0 ``black_death_v3`` reports an agent's end one step late and reports time-limit
truncation as termination (so PPO would not bootstrap at time limits), and the concatenated
vec env has no ``seed()``, so ``PPO(..., seed=0)`` fails. This adapter does the bookkeeping
itself:

* ``n_envs`` copies of the env, each contributing ``len(possible_agents)`` slots.
* A slot whose agent ends reports ``done`` at exactly that step, with
  ``info["terminal_observation"]``, ``info["TimeLimit.truncated"]`` (true only for a time
  limit, so SB3 bootstraps the value there) and ``info["episode"] = {"r", "l", "t"}``.
* Until its env resets, a finished agent's slot is padding: observation 0, reward 0, its action
  ignored, ``info["padding"] = True``. When every agent of an env has ended, the env resets and
  the padding segment ends with ``done`` (terminal observation 0, no bootstrap), so padding never
  leaks value into a real agent's return.
* Reset seeds come from :func:`apf_marl.training.splits.train_seed`, disjoint from every
  evaluation seed; ``seed(s)`` (what ``PPO(..., seed=s)`` calls) makes the run reproducible.
"""

from __future__ import annotations

import time
from typing import Any, Callable, Mapping, Sequence

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvStepReturn

from apf_marl.training.features import PolicyFeatures
from apf_marl.training.splits import train_seed

__all__ = ["SwarmVecEnv"]


class SwarmVecEnv(VecEnv):
    """``n_envs`` ParallelEnvs as one SB3 VecEnv of ``n_envs × n_agents`` slots.

    ``env_fns``: callables making the envs (all with the same agents and spaces).
    ``features``: feed :class:`PolicyFeatures` rather than the raw observation.
    ``command_only``: the policy outputs the 3 command slots [v, ω, μ]; any message slots of
    the env's action are sent as 0.  ``feature_switches``: the features' optional blocks
    (:meth:`TrainConfig.feature_switches`).
    """

    def __init__(
        self,
        env_fns: Sequence[Callable[[], Any]],
        seed: int | None = None,
        features: bool = True,
        command_only: bool = True,
        feature_switches: Mapping[str, Any] | None = None,
    ) -> None:
        if not env_fns:
            raise ValueError("env_fns must hold at least one env factory")
        self.envs = [fn() for fn in env_fns]
        first = self.envs[0]
        self.agent_names = list(first.possible_agents)
        for e in self.envs[1:]:
            if list(e.possible_agents) != self.agent_names:
                raise ValueError("every env of a SwarmVecEnv must have the same possible_agents")
        self.n_agents = len(self.agent_names)
        self._slot = {a: k for k, a in enumerate(self.agent_names)}  # agent → slot offset in its env
        a0 = self.agent_names[0]
        raw_obs = first.observation_space(a0)
        self.raw_action_space = first.action_space(a0)
        self.features = (
            PolicyFeatures(first.layout, first.scenario, extra=raw_obs.shape[0] - first.layout.size,
                           **(feature_switches or {}))
            if features else None
        )
        obs_space = self.features.space if features else raw_obs
        self.command_only = command_only and self.raw_action_space.shape[0] > 3
        act_space = spaces.Box(-1.0, 1.0, (3,), dtype=np.float32) if self.command_only else self.raw_action_space
        super().__init__(len(self.envs) * self.n_agents, obs_space, act_space)
        self.render_mode = None
        self._base_seed = int(np.random.SeedSequence().generate_state(1)[0]) if seed is None else int(seed)
        self._episode = [0] * len(self.envs)
        self._alive = np.zeros(self.num_envs, dtype=bool)
        self._return = np.zeros(self.num_envs)
        self._length = np.zeros(self.num_envs, dtype=np.int64)
        self._t0 = time.perf_counter()
        self._actions: np.ndarray | None = None
        self.reset_seeds_used: list[list[int]] = [[] for _ in self.envs]

    # -- helpers --------------------------------------------------------------------------------
    def _encode(self, obs: np.ndarray) -> np.ndarray:
        return self.features(obs) if self.features is not None else np.asarray(obs, dtype=np.float32)

    def _zero_obs(self) -> np.ndarray:
        return np.zeros(self.observation_space.shape, dtype=np.float32)

    def _reset_env(self, e: int, out: np.ndarray) -> None:
        reset_seed = train_seed(self._base_seed, e, self._episode[e])
        self._episode[e] += 1
        self.reset_seeds_used[e].append(reset_seed)
        obs, _ = self.envs[e].reset(seed=reset_seed)
        lo = e * self.n_agents
        names = [a for a in self.agent_names if a in obs]
        encoded = self._encode(np.stack([obs[a] for a in names]))
        out[lo : lo + self.n_agents] = 0.0
        for k, a in enumerate(names):
            j = lo + self._slot[a]
            out[j] = encoded[k]
            self._alive[j] = True
        self._return[lo : lo + self.n_agents] = 0.0
        self._length[lo : lo + self.n_agents] = 0

    # -- VecEnv ---------------------------------------------------------------------------------
    def seed(self, seed: int | None = None) -> Sequence[int | None]:
        """Reseed: the next reset of sub-env e draws ``train_seed(seed, e, 0)``, and so on."""
        if seed is not None:
            self._base_seed = int(seed)
            self._episode = [0] * len(self.envs)
        return [self._base_seed] * self.num_envs

    def reset(self) -> np.ndarray:
        out = np.zeros((self.num_envs, *self.observation_space.shape), dtype=np.float32)
        for e in range(len(self.envs)):
            self._reset_env(e, out)
        self.reset_infos = [{} for _ in range(self.num_envs)]
        return out

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)

    def step_wait(self) -> VecEnvStepReturn:
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async()")
        actions = self._actions.reshape(self.num_envs, -1)
        if not np.isfinite(actions).all():
            bad = np.flatnonzero(~np.isfinite(actions).all(axis=1)).tolist()
            raise ValueError(f"non-finite actions in slots {bad}")
        obs_out = np.zeros((self.num_envs, *self.observation_space.shape), dtype=np.float32)
        rewards = np.zeros(self.num_envs, dtype=np.float32)
        dones = np.zeros(self.num_envs, dtype=bool)
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for e, env in enumerate(self.envs):
            lo = e * self.n_agents
            live = list(env.agents)
            act = {}
            for a in live:
                j = lo + self._slot[a]
                if self.command_only:
                    full = np.zeros(self.raw_action_space.shape, dtype=np.float32)
                    full[:3] = actions[j]
                    act[a] = full
                else:
                    act[a] = actions[j].astype(np.float32)
            obs, rew, term, trunc, info = env.step(act)
            names = list(obs)
            encoded = self._encode(np.stack([obs[a] for a in names])) if names else None
            for k, a in enumerate(names):
                j = lo + self._slot[a]
                rewards[j] = rew[a]
                self._return[j] += rew[a]
                self._length[j] += 1
                slot_info = dict(info[a])
                if term[a] or trunc[a]:
                    dones[j] = True
                    self._alive[j] = False
                    slot_info["terminal_observation"] = encoded[k]
                    slot_info["TimeLimit.truncated"] = bool(trunc[a] and not term[a])
                    slot_info["is_success"] = bool(info[a].get("goal_reached", False))
                    slot_info["episode"] = {
                        "r": float(self._return[j]),
                        "l": int(self._length[j]),
                        "t": round(time.perf_counter() - self._t0, 6),
                    }
                else:
                    obs_out[j] = encoded[k]
                infos[j] = slot_info
            for j in range(lo, lo + self.n_agents):
                if not self._alive[j] and not dones[j]:
                    infos[j] = {"padding": True}
            if not env.agents:
                padding = [j for j in range(lo, lo + self.n_agents) if not dones[j]]
                self._reset_env(e, obs_out)
                for j in padding:
                    dones[j] = True
                    infos[j] = {"padding": True, "terminal_observation": self._zero_obs(), "TimeLimit.truncated": False}
        self._actions = None
        return obs_out, rewards, dones, infos

    def close(self) -> None:
        for env in self.envs:
            env.close()

    def _env_of(self, indices: Any) -> list[Any]:
        return [self.envs[i // self.n_agents] for i in self._get_indices(indices)]

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(env, attr_name) for env in self._env_of(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        for env in self._env_of(indices):
            setattr(env, attr_name, value)

    def env_method(self, method_name: str, *method_args: Any, indices: Any = None, **method_kwargs: Any) -> list[Any]:
        return [getattr(env, method_name)(*method_args, **method_kwargs) for env in self._env_of(indices)]

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [None] * self.num_envs
