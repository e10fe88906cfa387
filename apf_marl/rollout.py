"""Fly one episode of an env with a controller and record what happened."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["CRASH_EVENTS", "Episode", "run_episode"]

CRASH_EVENTS = ("obstacle", "uav", "out_of_bounds")
"""The end events counted as collisions (``Episode.collisions``, the ``collisions`` metric)."""


@dataclass
class Episode:
    """A recorded episode.  Per-step arrays have shape ``(T + 1, N, ...)``; entries after an
    agent ended are NaN (its final state, at its end step, is kept).

    ``events[agent]`` is ``"goal"``, ``"obstacle"``, ``"uav"``, ``"out_of_bounds"``,
    ``"truncated"`` or ``None`` (still flying when the recording stopped).
    """

    scenario: str
    agents: list[str]
    positions: np.ndarray
    velocities: np.ndarray
    speeds: np.ndarray
    headings: np.ndarray
    gammas: np.ndarray
    events: dict[str, str | None]
    end_step: dict[str, int]
    min_separation_agent: np.ndarray
    min_clearance_agent: np.ndarray
    starts: np.ndarray
    goals: np.ndarray
    dt: float
    safe_distance: float
    uav_kind: str
    act_time: float
    wall_time: float
    steps: int
    clearances: np.ndarray | None = None
    """``(T + 1, N)`` each agent's smallest obstacle clearance at each sample (inf: no obstacle)."""
    separations: np.ndarray | None = None
    """``(T + 1, N)`` each agent's smallest distance to another live UAV (inf: none)."""
    final_in_u: np.ndarray | None = None
    """``(N,)`` whether each agent's last position lies inside a U-shape's cavity."""
    max_speed: float = 20.0
    """v_max of the scenario's UAV type, m/s (the failure modes' motion thresholds)."""
    goal_track: np.ndarray | None = None
    """``(T + 1, N, 3)`` every goal at every step, when goals move (None: they stand at ``goals``)."""
    obstacle_track: np.ndarray | None = None
    """``(T + 1, n_obstacles, 3)`` every obstacle's centre at every step, when obstacles move."""
    formation_offsets: np.ndarray | None = None
    """``(N, 3)`` each agent's slot in the leader's frame, when the scenario has a formation."""
    formation_leader: int = 0
    formation_tolerance: float = 10.0
    formation_frame: str = "leader"
    """``leader``: the slots turn with the leader's heading; ``world``: they keep pointing east."""

    @property
    def success(self) -> bool:
        """Seed 000's criterion: every agent reached its goal, none collided, within max_steps."""
        return all(e == "goal" for e in self.events.values())

    @property
    def collisions(self) -> int:
        """Agents whose mission ended in an obstacle, another UAV or outside the field."""
        return sum(e in CRASH_EVENTS for e in self.events.values())

    @property
    def min_separation(self) -> float:
        return float(np.min(self.min_separation_agent, initial=np.inf))

    @property
    def min_clearance(self) -> float:
        return float(np.min(self.min_clearance_agent, initial=np.inf))


def run_episode(env: Any, controller: Any, seed: int | None = None, max_steps: int | None = None) -> Episode:
    """Reset ``env`` with ``seed``, fly ``controller`` until every agent ended (or ``max_steps``).

    ``act_time`` is the controller's mean compute time per step (s), ``wall_time`` the whole
    mission's wall time (s), both measured here.
    """
    t_start = time.perf_counter()
    observations, _ = env.reset(seed=seed)
    controller.reset(seed=seed)
    world = env.world
    names = list(env.possible_agents)
    index = {a: i for i, a in enumerate(names)}
    n = len(names)
    limit = env.scenario.max_steps if max_steps is None else min(max_steps, env.scenario.max_steps)
    sources = {"p": lambda: world.position, "v": lambda: world.velocity, "s": lambda: world.speed,
               "h": lambda: world.heading, "g": lambda: world.gamma}
    if world.goals_move:
        sources["goal"] = lambda: world.goal
    if world.obstacles.moving:
        sources["obstacle"] = lambda: world.obstacles.center
    # one row per step, filled in place; rows after an agent's end become NaN at the end
    rec = {k: np.empty((limit + 1,) + np.shape(get()), dtype=float) for k, get in sources.items()}
    for k, get in sources.items():
        rec[k][0] = get()
    events: dict[str, str | None] = {a: None for a in names}
    end_step: dict[str, int] = {}
    clear = np.full((limit + 1, n), np.inf)
    sep = np.full((limit + 1, n), np.inf)
    if world.obstacles.n:
        clear[0] = world.clearance.min(axis=1)
    sep[0] = world.separation  # inf for a lone UAV
    steps, act_time = 0, 0.0
    while env.agents and steps < limit:
        t0 = time.perf_counter()
        actions = controller.act({a: observations[a] for a in env.agents})
        act_time += time.perf_counter() - t0
        observations, _, term, trunc, infos = env.step(actions)
        steps += 1
        for k, get in sources.items():
            rec[k][steps] = get()
        live = np.zeros(n, dtype=bool)
        live[[index[a] for a in infos]] = True
        for a, info in infos.items():
            i = index[a]
            sep[steps, i] = info["min_separation"]
            if term[a] or trunc[a]:
                events[a] = info["event"] if term[a] else "truncated"
                end_step[a] = steps
        if world.obstacles.n:
            clear[steps, live] = world.clearance[live].min(axis=1)
    for k in rec:
        rec[k] = rec[k][: steps + 1]
        if k in ("goal", "obstacle"):  # the world's, not an agent's: kept to the end
            continue
        for a, e in end_step.items():
            rec[k][e + 1 :, index[a]] = np.nan
    clear, sep = clear[: steps + 1], sep[: steps + 1]
    for a, e in end_step.items():
        clear[e + 1 :, index[a]] = np.nan
        sep[e + 1 :, index[a]] = np.nan
    last = np.array([rec["p"][end_step.get(a, steps), index[a]] for a in names])
    return Episode(
        scenario=env.scenario.name,
        agents=names,
        positions=np.array(rec["p"]),
        velocities=np.array(rec["v"]),
        speeds=np.array(rec["s"]),
        headings=np.array(rec["h"]),
        gammas=np.array(rec["g"]),
        events=events,
        end_step=end_step,
        min_separation_agent=np.nanmin(sep, axis=0, initial=np.inf),
        min_clearance_agent=np.nanmin(clear, axis=0, initial=np.inf),
        starts=np.array([a.start for a in env.field_agents], dtype=float),
        goals=np.array([a.goal for a in env.field_agents], dtype=float),
        dt=env.scenario.dt,
        safe_distance=env.scenario.uav.safe_distance,
        uav_kind=env.scenario.uav.kind,
        act_time=act_time / max(steps, 1),
        wall_time=time.perf_counter() - t_start,
        steps=steps,
        clearances=clear,
        separations=sep,
        final_in_u=world.obstacles.in_u_cavity(last),
        max_speed=float(env.scenario.uav.speed[1]),
        goal_track=rec.get("goal"),
        obstacle_track=rec.get("obstacle"),
        **_formation(env.scenario, n),
    )


def _formation(scenario: Any, n: int) -> dict[str, Any]:
    f = scenario.formation
    if f is None:
        return {}
    return {"formation_offsets": np.array(f.offsets(n), dtype=float), "formation_leader": f.leader,
            "formation_tolerance": f.tolerance, "formation_frame": f.frame}
