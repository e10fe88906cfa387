"""Fly one episode of an env with a controller and record what happened."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["Episode", "run_episode"]


@dataclass
class Episode:
    """A recorded episode: positions ``(T + 1, N, 3)`` (NaN after an agent ended), events."""

    agents: list[str]
    positions: np.ndarray
    speeds: np.ndarray
    events: dict[str, str | None]
    end_step: dict[str, int]
    min_separation: float
    min_clearance: float
    starts: np.ndarray
    goals: np.ndarray
    dt: float
    infos: list[dict[str, Any]] = field(default_factory=list)

    @property
    def success(self) -> bool:
        return all(e == "goal" for e in self.events.values())

    @property
    def collisions(self) -> int:
        return sum(e in ("obstacle", "uav", "out_of_bounds") for e in self.events.values())


def run_episode(env: Any, controller: Any, seed: int | None = None, max_steps: int | None = None) -> Episode:
    """Reset ``env`` with ``seed``, fly ``controller`` until every agent ended (or ``max_steps``)."""
    observations, _ = env.reset(seed=seed)
    controller.reset(seed=seed)
    world = env.world
    names = env.possible_agents
    pos = [world.position.copy()]
    spd = [world.speed.copy()]
    events: dict[str, str | None] = {a: None for a in names}
    end_step: dict[str, int] = {}
    min_sep, min_clear = np.inf, np.inf
    steps = 0
    while env.agents and (max_steps is None or steps < max_steps):
        actions = controller.act({a: observations[a] for a in env.agents})
        observations, _, term, trunc, infos = env.step(actions)
        steps += 1
        p = world.position.copy()
        p[~world.active & ~np.isin(np.arange(world.n), [names.index(a) for a in infos])] = np.nan
        pos.append(p)
        spd.append(world.speed.copy())
        for a, info in infos.items():
            min_sep = min(min_sep, info["min_separation"])
            if term[a] or trunc[a]:
                events[a] = info["event"] if term[a] else "truncated"
                end_step[a] = steps
        if world.obstacles.n:
            live = np.array([names.index(a) for a in infos])
            min_clear = min(min_clear, float(world.clearance[live].min()))
    starts = np.array([a.start for a in env.field_agents])
    goals = np.array([a.goal for a in env.field_agents])
    return Episode(names, np.array(pos), np.array(spd), events, end_step, float(min_sep), float(min_clear), starts, goals, env.scenario.dt)
