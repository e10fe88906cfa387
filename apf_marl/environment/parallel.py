"""The native PettingZoo ParallelEnv over :class:`apf_marl.world.World`."""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from apf_marl._fast import clip
from gymnasium import spaces
from gymnasium.utils import seeding
from pettingzoo import ParallelEnv

from apf_marl import _jit, scenarios
from apf_marl.environment import compiled as compiled_env
from apf_marl.environment.observation import ObservationLayout, ObservationRanges, decode
from apf_marl.environment.rewards import heading_turned, overspeed_excess, step_rewards
from apf_marl.environment.state import StateLayout
from apf_marl.scenarios.spec import AgentSpec, Scenario
from apf_marl.world import DataLink, UavLimits, World

__all__ = ["EVENT_CODES", "StepArrays", "UavSwarmEnv"]

EVENT_CODES = {None: 0, "goal": 1, "obstacle": 2, "uav": 3, "out_of_bounds": 4}
"""``info["event_code"]``: the event as an integer, for frameworks that keep numeric infos only."""

GRAVITY = 9.81
"""m/s², for a fixed wing's coordinated-turn limit g·tan(φ_max)."""


class StepArrays(NamedTuple):
    """One step of :meth:`UavSwarmEnv.advance`, arrays over all N UAVs (rows of UAVs that were
    not live before the step are stale: ignore them)."""

    observation: np.ndarray  # (N, D) float32
    reward: np.ndarray  # (N,)
    terminated: np.ndarray  # (N,) bool: reached its goal, collided or left the bounds on this step
    truncated: bool  # the time limit: every UAV live before the step is truncated
    live: np.ndarray  # (N,) bool: flying before the step
    events: Any  # apf_marl.world.StepEvents
    distance_to_goal: np.ndarray  # (N,) m
    min_separation: np.ndarray  # (N,) m, to the UAVs live before the step


class UavSwarmEnv(ParallelEnv):
    """3D UAVs among cylinders, boxes and U-shapes, talking over a delayed, lossy data link.

    ## Description
    Each agent is one UAV with the point-mass kinematics of seed 000 §1 (airspeed v, heading φ,
    flight-path angle γ; controls ζ = [v, ω, μ]) flying from its start to its goal.  Obstacles
    may move.  Every UAV broadcasts its state and a short message every step; neighbors receive
    it after ``link.delay`` seconds unless it is lost (probability ``link.drop``) or out of range.

    ## Action Space
    ``Box(-1, 1, (3 + m,), float32)``: the normalised ζ command (−1 → lower bound, +1 → upper
    bound of v, ω, μ), then m = ``link.message_size`` message values broadcast with the UAV's
    next packet.  Values outside [-1, 1] are clipped; actions for agents that have finished are
    ignored (as stock PettingZoo envs do; ``strict_actions=True`` refuses them); a wrong shape, a
    NaN or inf, an unknown agent name or a missing live agent raises ``ValueError``.

    ## Observation Space
    One float32 ``Box`` vector per agent; the layout is documented in
    :mod:`apf_marl.environment.observation` and docs/observation.md, and :meth:`decode` names the slots.

    ## Rewards
    Per agent per step, weights from the scenario's ``rewards`` section (docs/env.md):
    progress toward the goal, a goal bonus, a collision penalty, a separation-violation penalty
    and a control-effort penalty.

    ## Starting State
    From the scenario's ``agents`` list, or drawn by its ``generator`` from the reset seed.

    ## Episode End
    An agent terminates when it reaches its goal, collides (obstacle or UAV) or leaves the
    bounds; it is then removed from ``agents``.  Every agent still flying at the start of step
    ``max_steps`` is truncated at its end; one that also reached its goal or failed on that step
    is terminated as well (terminated wins for bootstrapping), so that a framework that ends the
    episode when all agents are truncated (RLlib) sees it end.  ``infos[agent]`` (at reset too,
    with the same keys) carries ``event`` (``"goal"``, ``"obstacle"``, ``"uav"``,
    ``"out_of_bounds"`` or ``None``) and its ``event_code`` (:data:`EVENT_CODES`),
    ``collided_with`` (an obstacle id or agent name, or ``None``) and ``collided_with_id`` (the
    obstacle id or agent index, −1), ``goal_reached``, ``distance_to_goal`` and
    ``min_separation`` (m; inf for a UAV alone).

    ## Arguments
    ``scenario``: a bundled name (``apf_marl.scenarios.names()``), a YAML path, a dict or a
    :class:`~apf_marl.scenarios.Scenario`; ``render_mode``: ``None``, ``"rgb_array"`` or
    ``"human"``; ``strict_actions``: refuse actions for finished agents; ``numeric_infos``:
    infos without the two fields that are strings or ``None`` (``event``, ``collided_with``), for
    frameworks that turn every info into a tensor (TorchRL, BenchMARL); ``max_cycles``:
    PettingZoo's name for ``max_steps``; ``**overrides`` patch the scenario (e.g.
    ``link={"drop": 0.2}``).

    ## Version History
    * v0: initial release.
    """

    metadata = {
        "name": "apf_marl_v0",
        "render_modes": ["human", "rgb_array"],
        "is_parallelizable": True,
        "render_fps": 10,
    }

    def __init__(
        self,
        scenario: str | dict[str, Any] | Scenario = "crossing_3uav",
        render_mode: str | None = None,
        strict_actions: bool = False,
        numeric_infos: bool = False,
        max_cycles: int | None = None,
        **overrides: Any,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode {render_mode!r} is not supported; allowed: None, "
                + ", ".join(repr(m) for m in self.metadata["render_modes"])
            )
        if max_cycles is not None:
            if "max_steps" in overrides and overrides["max_steps"] != max_cycles:
                raise ValueError(f"max_cycles={max_cycles!r} and max_steps={overrides['max_steps']!r} disagree; "
                                 "give one (max_cycles is PettingZoo's name for max_steps)")
            overrides["max_steps"] = max_cycles
        self.scenario = scenarios.load(scenario, **overrides)
        self.render_mode = render_mode
        self.strict_actions = bool(strict_actions)
        self.numeric_infos = bool(numeric_infos)
        s = self.scenario
        self._charge_zones = compiled_env.charge_zones(s)
        self._reward_weights = compiled_env.reward_weights(s.rewards)
        """The reward kernel's constants, read once from the scenario (frozen) rather than at every step."""
        self.possible_agents = s.agent_names
        n = len(self.possible_agents)
        k = s.observation.neighbors
        self.layout = ObservationLayout(
            n_neighbors=min(n - 1, 6) if k is None else k,
            n_obstacles=s.observation.obstacles,
            message_size=s.link.message_size,
            gamma_bounds=tuple(s.uav.flight_path_angle),
            ranges=ObservationRanges.from_scenario(s),
        )
        obs_space = self.layout.space()
        act_space = spaces.Box(-1.0, 1.0, (3 + s.link.message_size,), np.float32)
        self.state_layout = StateLayout.from_scenario(s)
        self.state_space = self.state_layout.space()
        """The global state's space (:meth:`state`; docs/env.md)."""
        self.observation_spaces = {a: obs_space for a in self.possible_agents}
        self.action_spaces = {a: act_space for a in self.possible_agents}
        self.limits = UavLimits(
            speed=tuple(s.uav.speed),
            turn_rate=tuple(s.uav.turn_rate),
            climb_rate=tuple(s.uav.climb_rate),
            flight_path_angle=tuple(s.uav.flight_path_angle),
            max_acceleration=s.uav.max_acceleration,
            max_lateral_acceleration=(None if s.uav.max_bank is None
                                      else GRAVITY * math.tan(s.uav.max_bank)),  # a coordinated turn's limit
            max_bank_rate=s.uav.max_bank_rate,
        )
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents: list[str] = []
        self._live: set[str] = set()
        self.world: World | None = None
        self._np_random: np.random.Generator | None = None
        self._np_random_seed: int | None = None
        self._renderer: Any = None
        self._obstacle_prototype: Any = None

    # -- spaces --------------------------------------------------------------------------------
    def observation_space(self, agent: str) -> spaces.Box:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Box:
        return self.action_spaces[agent]

    def state(self) -> np.ndarray:
        """The global state (every UAV and obstacle; :mod:`apf_marl.environment.state`), for
        centralised critics; ``decode_state`` names its slots."""
        if self.world is None:
            raise ValueError("state() called before reset()")
        return self.state_layout.encode(self.world)

    def decode_state(self, state: np.ndarray) -> dict[str, Any]:
        """Named fields of a :meth:`state` (one or a batch)."""
        return self.state_layout.decode(state)

    def decode(self, observation: np.ndarray) -> dict[str, Any]:
        """Named fields of an observation of this env (see :func:`apf_marl.environment.observation.decode`)."""
        return decode(observation, self.layout)

    # -- episode -------------------------------------------------------------------------------
    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict[str, Any]]]:
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"seed must be a non-negative int or None, got {seed!r}")
        if seed is not None or self._np_random is None:
            self._np_random, self._np_random_seed = seeding.np_random(seed)
        # one stream each; a new stream is spawned last, so the earlier ones keep their draws
        field_rng, link_rng, wind_rng, motion_rng = self._np_random.spawn(4)
        s = self.scenario
        if s.generator is not None:
            agents, obstacle_specs, category = scenarios.generate_field(s, field_rng)
        else:
            agents, obstacle_specs, category = s.agents, s.obstacles, "fixed"
        self.field_category: str = category
        """The field's category: a generator's (``monte_carlo_5km_v2``), ``all`` or ``fixed``."""
        self.field_agents: list[AgentSpec] = agents
        self.field_obstacles = obstacle_specs
        self.world = self._build_world(agents, obstacle_specs, link_rng, wind_rng, motion_rng)
        self.agents = self.possible_agents[:]
        self._live = set(self.agents)
        self._trails: list[np.ndarray] = [self.world.position.copy()]
        to_goal = self.world.goal - self.world.position
        self._goal_distance = np.sqrt((to_goal * to_goal).sum(axis=1))
        obs = self.layout.encode(self.world, s.uav.sensing_range)
        observations = {a: obs[i] for i, a in enumerate(self.agents)}
        separation = self.world.separation.tolist()
        infos = {a: self._info((None, None), self._goal_distance[i], separation[i])
                 for i, a in enumerate(self.agents)}
        if self.render_mode == "human":
            self.render()
        return observations, infos

    def _build_world(self, agents: list[AgentSpec], obstacle_specs: list, rng: np.random.Generator,
                     wind_rng: np.random.Generator, motion_rng: np.random.Generator) -> World:
        s = self.scenario
        start = np.array([a.start for a in agents], dtype=float)
        goal = np.array([a.goal for a in agents], dtype=float)
        to_goal = goal - start
        heading = np.array(
            [a.heading if a.heading is not None else math.atan2(float(d[1]), float(d[0]))
             for a, d in zip(agents, to_goal)]
        )
        speed = np.array([a.speed if a.speed is not None else s.uav.speed[1] for a in agents])
        speed = clip(speed, *s.uav.speed)
        m = s.link.message_size
        link = DataLink(len(agents), 6 + m, s.dt, s.link.delay, s.link.drop, s.link.range, s.link.max_age,
                        max_steps=s.max_steps)
        return World(
            start=start,
            goal=goal,
            heading=heading,
            speed=speed,
            obstacles=self._obstacles(obstacle_specs),
            limits=self.limits,
            radius=s.uav.radius,
            goal_radius=s.uav.goal_radius,
            bounds=(np.array(s.bounds.min), np.array(s.bounds.max)),
            wind=scenarios.wind_model(s),
            dt=s.dt,
            link=link,
            message_size=m,
            rng=rng,
            sensing_range=s.uav.sensing_range,
            wind_rng=wind_rng,
            goal_velocity=np.array([a.goal_velocity for a in agents], dtype=float),
            goal_steering=scenarios.goal_steering(agents),
            obstacle_steering=scenarios.obstacle_steering(obstacle_specs),
            motion_rng=motion_rng,
        )

    def _obstacles(self, specs: list) -> Any:
        """The field's obstacles, built; a scenario's fixed obstacles are built once and cloned."""
        if self.scenario.generator is not None:
            return scenarios.build_obstacles(specs)
        if self._obstacle_prototype is None:
            self._obstacle_prototype = scenarios.build_obstacles(specs)
        return self._obstacle_prototype.clone()

    def _action_array(self, actions: dict[str, Any]) -> np.ndarray:
        if self.world is None:
            raise ValueError("step() called before reset()")
        if not self.agents:
            raise ValueError("step() called after every agent finished; call reset()")
        live = self._live if len(self._live) == len(self.agents) else set(self.agents)
        self._live = live
        extra = [a for a in actions if a not in live]
        if extra:
            unknown = [a for a in extra if a not in self._index]
            if unknown or self.strict_actions:
                raise ValueError(
                    f"actions for unknown or finished agents {unknown or extra}; live agents: {self.agents}"
                )
            actions = {a: actions[a] for a in self.agents if a in actions}  # finished agents: ignored
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"no action for live agents {missing}")
        dim = self.action_spaces[self.agents[0]].shape[0]
        try:
            stacked = np.array([actions[a] for a in self.agents], dtype=np.float64)
        except (ValueError, TypeError):
            stacked = None
        if stacked is None or stacked.shape != (len(self.agents), dim):
            for a in self.agents:
                shape = np.shape(actions[a])
                if shape != (dim,):
                    raise ValueError(f"action of {a!r} has shape {shape}; expected ({dim},)")
            raise ValueError(f"actions must be numeric arrays of shape ({dim},)")
        if not math.isfinite(stacked.sum()) and not np.isfinite(stacked).all():  # sum: the cheap test
            bad = [a for a, row in zip(self.agents, stacked) if not np.all(np.isfinite(row))]
            raise ValueError(f"actions of {bad} contain NaN or inf")
        clipped = np.minimum(np.maximum(stacked, -1.0), 1.0)
        if len(self.agents) == self.world.n:  # all live: self.agents is possible_agents, in order
            return clipped
        full = np.zeros((self.world.n, dim))
        full[[self._index[a] for a in self.agents]] = clipped
        return full

    def step(self, actions: dict[str, Any]) -> tuple[dict, dict, dict, dict, dict]:
        live = [self._index[a] for a in self.agents]
        out = self.advance(self._action_array(actions))
        names = self.possible_agents
        ended = out.terminated.tolist()
        reward_list = out.reward.tolist()
        event_names = self._event_names(out.events)
        d_list, sep_list = out.distance_to_goal.tolist(), out.min_separation.tolist()
        truncate = out.truncated
        observations, rew, term, trunc, infos = {}, {}, {}, {}, {}
        for i in live:
            a = names[i]
            observations[a] = out.observation[i]
            rew[a] = reward_list[i]
            term[a] = ended[i]
            trunc[a] = truncate  # at the time limit every agent of the step is truncated (see Episode End)
            infos[a] = self._info(event_names[i], d_list[i], sep_list[i])
        self.agents = [a for a in self.agents if not (term[a] or trunc[a])]
        self._live = set(self.agents)
        if self.render_mode is not None:
            self._trails.append(self.world.position.copy())
            if self.render_mode == "human":
                self.render()
        return observations, rew, term, trunc, infos

    def advance(self, action: np.ndarray) -> StepArrays:
        """One step from ``action (N, 3 + m)`` (every UAV's row, clipped to [-1, 1]; rows of UAVs
        that have ended are ignored), as arrays over all UAVs — what :meth:`step` packs into its
        dicts, and what :func:`apf_marl.vector_env` steps B of at once.  It does not update
        ``agents``; :meth:`step` does."""
        world, s = self.world, self.scenario
        was_active = world.active.copy()
        d_prev = self._goal_distance
        heading_before = world.heading.copy()
        events = world.step(action)
        if _jit.ENABLED:
            d_now, min_sep, rewards = compiled_env.step_outcome(
                world.goal, world.position, world.separation, world.clearance, d_prev, action, events.reached,
                events.failed, s.uav.speed[1] * s.dt, self._charge_zones, self._reward_weights,
                heading_before, world.heading, world.speed,
            )
        else:
            to_goal = world.goal - world.position
            d_now = np.sqrt((to_goal * to_goal).sum(axis=1))
            min_sep = world.separation
            nearest = world.clearance.min(axis=1, initial=np.inf)
            z = compiled_env.ChargeZones(*self._charge_zones)
            safe, buffer = z.safe_distance, z.buffer
            rewards = step_rewards(
                s.rewards,
                (d_prev - d_now) / (s.uav.speed[1] * s.dt),
                events.reached,
                events.failed,
                min_sep < buffer,
                nearest < buffer,
                (min_sep < safe) | (nearest < safe),
                clip(action[:, 1:3], -1.0, 1.0),
                heading_turned(heading_before, world.heading),
                overspeed_excess(world.speed, nearest, safe, z.turn_rate, z.speed_max),
            )
        self._goal_distance = d_now
        obs = self.layout.encode(world, s.uav.sensing_range)
        return StepArrays(obs, rewards, events.ended & was_active, bool(world.steps >= s.max_steps), was_active,
                          events, d_now, min_sep)

    def _info(self, event: tuple[str | None, Any], distance_to_goal: float, min_separation: float) -> dict[str, Any]:
        name, other = event
        info: dict[str, Any] = {} if self.numeric_infos else {"event": name, "collided_with": other}
        info.update({
            "event_code": EVENT_CODES[name],
            "collided_with_id": -1 if other is None else (other if name == "obstacle" else self._index[other]),
            "goal_reached": name == "goal",
            "distance_to_goal": float(distance_to_goal),
            "min_separation": float(min_separation),
        })
        return info

    def _event_names(self, events: Any) -> list[tuple[str | None, Any]]:
        """Per UAV: (event name or None, the obstacle id or agent name it collided with)."""
        out: list[tuple[str | None, Any]] = [(None, None)] * len(self.possible_agents)
        if not events.ended.any():
            return out
        for i in np.flatnonzero(events.ended).tolist():
            if events.reached[i]:
                out[i] = ("goal", None)
            elif events.obstacle_hit[i] >= 0:
                out[i] = ("obstacle", int(events.obstacle_hit[i]))
            elif events.uav_hit[i] >= 0:
                out[i] = ("uav", self.possible_agents[int(events.uav_hit[i])])
            else:
                out[i] = ("out_of_bounds", None)
        return out

    # -- rendering -----------------------------------------------------------------------------
    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            import gymnasium

            gymnasium.logger.warn("render() called without a render_mode; nothing to draw")
            return None
        if self.world is None:
            raise ValueError("render() called before reset()")
        if self._renderer is None:
            from apf_marl.environment.render import Renderer

            self._renderer = Renderer(self.scenario, human=self.render_mode == "human")
        frame = self._renderer.draw(self.world, self._trails, self.field_obstacles)
        return frame if self.render_mode == "rgb_array" else None

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __getstate__(self) -> dict[str, Any]:
        """Pickling and deep copies leave the renderer (a matplotlib figure) behind; the copy
        draws a new one on its next ``render()``."""
        state = self.__dict__.copy()
        state["_renderer"] = None
        return state

    @property
    def np_random(self) -> np.random.Generator:
        if self._np_random is None:
            self._np_random, self._np_random_seed = seeding.np_random()
        return self._np_random
