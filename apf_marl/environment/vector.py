"""B independent worlds of one scenario stepped together, arrays shaped ``(B, N, …)``.

    >>> import apf_marl
    >>> vec = apf_marl.vector_env("crossing_3uav", num_envs=64)
    >>> obs, infos = vec.reset(seed=0)          # env b: the world of parallel_env().reset(seed=0 + b)
    >>> obs, rewards, terminations, truncations, infos = vec.step(actions)  # actions (64, 3, 3 + m)

Each sub-env is a :class:`~apf_marl.environment.parallel.UavSwarmEnv` stepped through
:meth:`~apf_marl.environment.parallel.UavSwarmEnv.advance` — the same code as ``env.step``
without its per-agent dicts — so env b is bit-identical to a single env with that seed and those
actions (``tests/test_vector.py``).  Conventions follow Gymnasium's ``VectorEnv`` in its
``same_step`` autoreset mode (docs/env.md, "Many worlds at once"):

* A slot (env b, UAV i) is **alive** while its UAV flies.  On the step it ends, its
  ``terminations`` (goal, collision, out of bounds) or ``truncations`` (the time limit) entry is
  True and its observation is its last one; afterwards, until its env resets, the slot is padding:
  observation 0, reward 0, both flags False, ``infos["alive"]`` False, its actions ignored.
* When every UAV of env b has ended, env b resets in the same step: ``obs[b]`` is the new
  episode's first observation, the step's observations are in ``infos["final_obs"][b]`` and
  ``infos["_final_obs"][b]`` is True.  The new episode's seed is ``autoreset_seed(b, episode)``
  when given, else env b's generator continues (as Gymnasium's sub-envs do).
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

import numpy as np
from gymnasium import spaces

from apf_marl import _jit
from apf_marl.environment import compiled_vector
from apf_marl.environment.parallel import EVENT_CODES, UavSwarmEnv

__all__ = ["UavSwarmVectorEnv"]

_CODE_OBSTACLE, _CODE_UAV, _CODE_GOAL, _CODE_OUT = (EVENT_CODES[k] for k in ("obstacle", "uav", "goal",
                                                                              "out_of_bounds"))


class UavSwarmVectorEnv:
    """``num_envs`` worlds of ``scenario`` (module doc).  ``overrides`` patch the scenario as
    :func:`apf_marl.parallel_env`'s do; ``autoreset_seed(env, episode) -> int`` seeds the
    automatic resets (episode 1, 2, ... of each env)."""

    metadata = {"autoreset_mode": "same_step"}

    def __init__(self, scenario: Any = "crossing_3uav", num_envs: int = 1,
                 autoreset_seed: Callable[[int, int], int] | None = None, **overrides: Any) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive int, got {num_envs!r}")
        first = UavSwarmEnv(scenario, **overrides)
        self.envs = [first] + [UavSwarmEnv(first.scenario) for _ in range(int(num_envs) - 1)]
        self.num_envs = int(num_envs)
        self.scenario = first.scenario
        self.layout = first.layout
        self.possible_agents = list(first.possible_agents)
        self.n_agents = len(self.possible_agents)
        self.autoreset_seed = autoreset_seed
        obs_space = first.observation_space(self.possible_agents[0])
        act_space = first.action_space(self.possible_agents[0])
        n, b = self.n_agents, self.num_envs
        self.single_observation_space = spaces.Box(np.broadcast_to(obs_space.low, (n, *obs_space.shape)),
                                                   np.broadcast_to(obs_space.high, (n, *obs_space.shape)),
                                                   dtype=np.float32)
        self.single_action_space = spaces.Box(-1.0, 1.0, (n, *act_space.shape), np.float32)
        self.observation_space = spaces.Box(np.broadcast_to(obs_space.low, (b, n, *obs_space.shape)),
                                            np.broadcast_to(obs_space.high, (b, n, *obs_space.shape)),
                                            dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (b, n, *act_space.shape), np.float32)
        self.alive = np.zeros((b, n), dtype=bool)
        """``(B, N)``: which UAVs fly (after the last reset or step)."""
        self.episodes = np.zeros(b, dtype=np.int64)
        """Episodes each env has started since the last :meth:`reset`."""
        self.reset_seeds: list[int | None] = [None] * b
        """The seed each env's current episode was reset with (None: its generator continued)."""
        self._slots: list[tuple | None] = [None] * b  # compiled_vector slots of the envs that step in one call
        self._loss_draws: list[np.ndarray | None] = [None] * b  # where each slot's link reads its loss draws
        self._typed: Any = None  # those slots as a numba typed list, and their env indices
        self._stale = True
        self._fast_rows = np.zeros(0, dtype=np.int64)
        self._fast_position: dict[int, int] = {}
        self._slow_rows: list[int] = list(range(b))
        self._lossy = self.scenario.link.drop > 0.0

    # -- reset -----------------------------------------------------------------------------------
    def _seeds(self, seed: int | Sequence[int | None] | None) -> list[int | None]:
        if seed is None:
            return [None] * self.num_envs
        if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
            if seed < 0:
                raise ValueError(f"seed must be non-negative, got {seed}")
            return [int(seed) + b for b in range(self.num_envs)]
        seeds = list(seed)
        if len(seeds) != self.num_envs:
            raise ValueError(f"seed: a list of {self.num_envs} seeds (one per env), got {len(seeds)}")
        return seeds

    def _reset_env(self, b: int, seed: int | None, obs: np.ndarray) -> None:
        env = self.envs[b]
        observations, _ = env.reset(seed=seed)
        self.reset_seeds[b] = seed
        for i, a in enumerate(self.possible_agents):
            obs[b, i] = observations[a]
        self.alive[b] = True
        slot = None
        if _jit.ENABLED and compiled_vector.eligible(env):
            self._loss_draws[b] = compiled_vector.loss_draw_array(env)
            slot = compiled_vector.slot_of(env, self._loss_draws[b])
        was_fast = self._slots[b] is not None
        self._slots[b] = slot
        if slot is not None and was_fast and self._typed is not None and b in self._fast_position:
            compiled_vector.replace_slot(self._typed, self._fast_position[b], slot)  # the same kind of world
        else:
            self._stale = True  # rebuilt before the next step

    def _fast_slots(self) -> tuple[Any, np.ndarray]:
        """The typed list of the envs that step in one compiled call, and their indices."""
        if self._stale:
            rows = [b for b, s in enumerate(self._slots) if s is not None]
            self._slow_rows = [b for b, s in enumerate(self._slots) if s is None]
            self._fast_rows = np.array(rows, dtype=np.int64)
            self._fast_position = {b: k for k, b in enumerate(rows)}
            self._typed = compiled_vector.slot_list([self._slots[b] for b in rows]) if rows else None
            self._stale = False
        return self._typed, self._fast_rows

    def reset(self, seed: int | Sequence[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Reset every env: ``seed`` an int s (env b gets s + b), a list of B seeds, or None."""
        obs = np.zeros(self.observation_space.shape, dtype=np.float32)
        for b, s in enumerate(self._seeds(seed)):
            self._reset_env(b, s, obs)
        self.episodes[:] = 0
        infos = self._infos(np.zeros(self.alive.shape, dtype=np.int64), np.full(self.alive.shape, -1),
                            np.stack([e._goal_distance for e in self.envs]),
                            np.stack([e.world.separation for e in self.envs]))
        return obs, infos

    # -- step ------------------------------------------------------------------------------------
    def _actions(self, actions: Any) -> np.ndarray:
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ValueError(f"actions: shape {a.shape}; expected {self.action_space.shape} (num_envs, agents, 3 + m)")
        if not np.isfinite(a.sum()):  # the cheap test; then which live rows
            bad = np.argwhere(self.alive & ~np.isfinite(a).all(axis=-1))
            if bad.size:
                raise ValueError(f"actions: NaN or inf for (env, agent) {[tuple(map(int, x)) for x in bad[:8]]}")
        return np.where(self.alive[..., None], np.minimum(np.maximum(a, -1.0), 1.0), 0.0)

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        """Step every env; ``actions (B, N, 3 + m)`` (rows of slots that are not alive are ignored)."""
        if self.envs[0].world is None:
            raise ValueError("step() called before reset()")
        act = self._actions(actions)
        shape = self.alive.shape
        obs = np.zeros(self.observation_space.shape, dtype=np.float32)
        rewards = np.zeros(shape)
        terminations = np.zeros(shape, dtype=bool)
        truncations = np.zeros(shape, dtype=bool)
        codes = np.zeros(shape, dtype=np.int64)
        other = np.full(shape, -1, dtype=np.int64)
        distance = np.zeros(shape)
        separation = np.zeros(shape)
        final_obs = np.zeros(self.observation_space.shape, dtype=np.float32)
        ended_envs = np.zeros(self.num_envs, dtype=bool)
        typed, fast = self._fast_slots()
        if typed is not None:
            if self._lossy:  # the link's losses, drawn where DataLink._send draws them
                n = self.n_agents
                for b in fast.tolist():
                    self._loss_draws[b][:] = self.envs[b].world.rng.random((n, n), dtype=np.float32)
            compiled_vector.step_worlds(typed, fast, act, self.alive, obs, rewards, terminations, truncations, codes,
                                        other, distance, separation)
        for b in self._slow_rows:
            env = self.envs[b]
            live = self.alive[b].copy()
            out = env.advance(act[b])
            obs[b] = np.where(live[:, None], out.observation, 0.0)
            rewards[b] = np.where(live, out.reward, 0.0)
            terminations[b] = out.terminated & live
            truncations[b] = live & out.truncated
            codes[b], other[b] = _event_codes(out.events, live)
            distance[b], separation[b] = out.distance_to_goal, out.min_separation
            self.alive[b] = live & ~(terminations[b] | truncations[b])
        for b in np.flatnonzero(~self.alive.any(axis=1)).tolist():
            ended_envs[b] = True
            final_obs[b] = obs[b]
            self.episodes[b] += 1
            seed = None if self.autoreset_seed is None else int(self.autoreset_seed(b, int(self.episodes[b])))
            self._reset_env(b, seed, obs)
        infos = self._infos(codes, other, distance, separation)
        infos["final_obs"], infos["_final_obs"] = final_obs, ended_envs
        return obs, rewards, terminations, truncations, infos

    def _infos(self, codes: np.ndarray, other: np.ndarray, distance: np.ndarray,
               separation: np.ndarray) -> dict[str, np.ndarray]:
        return {"alive": self.alive.copy(), "event_code": codes, "collided_with_id": other,
                "goal_reached": codes == _CODE_GOAL, "distance_to_goal": distance, "min_separation": separation}

    # -- the rest of the VectorEnv surface ----------------------------------------------------------
    def decode(self, observation: np.ndarray) -> dict[str, Any]:
        """Named fields of observations of this env, any leading shape (``(B, N, D)`` too)."""
        return self.envs[0].decode(observation)

    def state(self) -> np.ndarray:
        """``(B, state size)``: every env's global state (:meth:`UavSwarmEnv.state`)."""
        return np.stack([e.state() for e in self.envs])

    def close(self) -> None:
        for e in self.envs:
            e.close()

    def __repr__(self) -> str:
        return f"UavSwarmVectorEnv({self.scenario.name!r}, num_envs={self.num_envs})"


def _event_codes(events: Any, live: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per UAV the info ``event_code`` and ``collided_with_id`` of :meth:`UavSwarmEnv._info`."""
    codes = np.zeros(live.shape, dtype=np.int64)
    other = np.full(live.shape, -1, dtype=np.int64)
    ended = events.ended & live
    if not ended.any():
        return codes, other
    obstacle = ended & ~events.reached & (events.obstacle_hit >= 0)
    uav = ended & ~events.reached & ~obstacle & (events.uav_hit >= 0)
    codes[ended & events.reached] = _CODE_GOAL
    codes[obstacle], other[obstacle] = _CODE_OBSTACLE, events.obstacle_hit[obstacle]
    codes[uav], other[uav] = _CODE_UAV, events.uav_hit[uav]
    codes[ended & ~events.reached & ~obstacle & ~uav] = _CODE_OUT
    return codes, other
