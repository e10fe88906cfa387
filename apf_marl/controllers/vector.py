"""A scripted controller over a vector env: ``(B, N, D)`` observations in, ``(B, N, 3 + m)`` out.

    >>> vec = apf_marl.vector_env("monte_carlo_5km_swarm", num_envs=32)
    >>> ctrl = controllers.make_vector("negotiated_apf", vec)
    >>> obs, infos = vec.reset(seed=0)
    >>> ctrl.reset(seeds=vec.reset_seeds)
    >>> actions = ctrl.act(obs, infos["alive"])

Its actions are, bit for bit, those of one controller per env acting on that env's live agents
(``tests/test_vector.py``).  A controller whose action of each row depends on nothing but that
row and its memory (no random draws, no agent-index lookups: ``t_apf``, ``a_apf``, ``b_apf``,
``im_apf``) acts on every live row of every env in one call, each agent's memory keyed by env and
name; the others (the negotiated APF draws its priority tokens from a generator seeded per episode,
the formation controllers look agents up by index) keep one instance per env.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from apf_marl.controllers.base import Controller

__all__ = ["VectorController"]

ROW_INDEPENDENT = ("t_apf", "a_apf", "b_apf", "im_apf")
"""Controllers whose rows can share one instance across envs (module doc)."""


class VectorController:
    """Controller ``make(env)`` for each env of ``vec`` (a :class:`UavSwarmVectorEnv`), acting on
    the batch in one call (module doc)."""

    def __init__(self, make: Any, vec: Any, name: str) -> None:
        self.vec = vec
        self.names = list(vec.possible_agents)
        self.shared = name.partition("[")[0] in ROW_INDEPENDENT
        self.controllers: list[Controller] = [make(vec.envs[0])] if self.shared else [make(e) for e in vec.envs]
        self.keys = [[f"{b}/{a}" for a in self.names] for b in range(vec.num_envs)]
        self.action_size = self.controllers[0].action_size

    def reset(self, env: int | None = None, seeds: Sequence[int | None] | int | None = None) -> None:
        """Forget the memory of env ``env`` (None: every env), seeding its randomness with
        ``seeds`` (one per env, or the one env's)."""
        envs = range(self.vec.num_envs) if env is None else [env]
        seed_list = seeds if isinstance(seeds, (list, tuple, np.ndarray)) else [seeds] * len(envs)
        if len(seed_list) != len(envs):
            raise ValueError(f"seeds: one per env reset ({len(envs)}), got {len(seed_list)}")
        for b, s in zip(envs, seed_list):
            if self.shared:
                if env is None:
                    self.controllers[0].reset(None if s is None else int(s))
                    break
                for k in self.keys[b]:
                    self.controllers[0].memory.pop(k, None)
            else:
                self.controllers[b].reset(None if s is None else int(s))

    def act(self, observations: np.ndarray, alive: np.ndarray) -> np.ndarray:
        """``(B, N, 3 + m)`` float32 actions for ``observations (B, N, D)``; rows where ``alive``
        ``(B, N)`` is False are 0."""
        obs = np.asarray(observations, dtype=np.float64)
        out = np.zeros(obs.shape[:2] + (self.action_size,), dtype=np.float32)
        if self.shared:
            rows = np.argwhere(alive)
            if rows.size:
                keys = [self.keys[b][i] for b, i in rows.tolist()]
                out[alive] = self.controllers[0].act_batch(obs[alive], keys)
            return out
        for b, ctrl in enumerate(self.controllers):
            live = np.flatnonzero(alive[b])
            if live.size:
                out[b, live] = ctrl.act_batch(obs[b, live], [self.names[i] for i in live])
        return out
