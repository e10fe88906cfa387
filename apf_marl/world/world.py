"""The simulated world: UAV kinematics, moving obstacles, wind, events and the data link.

Numpy, no RL imports; with the ``fast`` extra the hot loops run as the bit-identical numba
kernels of :mod:`apf_marl.world.compiled`.  ``World.step`` applies one normalised command per
UAV, integrates, moves the obstacles, detects events along each step's swept path, retires UAVs
that ended, and runs the data link.  Every random draw uses the generator passed in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from apf_marl import _jit
from apf_marl._fast import clip, stack_last
from apf_marl.world import compiled

from apf_marl.world.kinematics import UavLimits, command_from_action, integrate
from apf_marl.world.link import DataLink
from apf_marl import slots as S
from apf_marl.world.motion import Steering, reflect
from apf_marl.world.obstacles import ObstacleField
from apf_marl.world.wind import WindModel

__all__ = ["StepEvents", "World", "first_entry"]

NO_EVENT = np.inf


def first_entry(r0: np.ndarray, w: np.ndarray, radius: float | np.ndarray) -> np.ndarray:
    """Smallest s ∈ [0, 1] with ‖r0 + w·s‖ ≤ radius, or inf if the relative path stays outside.

    ``r0`` and ``w`` have shape ``(..., 3)``: the start offset and its change over the step.
    """
    a = (w * w).sum(axis=-1)
    b = 2.0 * (r0 * w).sum(axis=-1)
    c = (r0 * r0).sum(axis=-1) - np.square(radius)
    disc = b * b - 4.0 * a * c
    with np.errstate(invalid="ignore", divide="ignore"):
        s = (-b - np.sqrt(np.maximum(disc, 0.0))) / (2.0 * a)
    hit = (disc >= 0.0) & (a > 0.0) & (s >= 0.0) & (s <= 1.0)
    return np.where(c <= 0.0, 0.0, np.where(hit, s, NO_EVENT))


@dataclass
class StepEvents:
    """What happened to each UAV during the last step (arrays over all UAVs).

    ``obstacle_hit`` / ``uav_hit`` hold the id of the obstacle or UAV hit, −1 for none.  At most
    one of reached / obstacle_hit / uav_hit / out_of_bounds is set per UAV: the first along the
    step's path (a failure wins a tie with the goal).
    """

    reached: np.ndarray
    obstacle_hit: np.ndarray
    uav_hit: np.ndarray
    out_of_bounds: np.ndarray
    failed: np.ndarray | None = None
    """Collided or left the bounds (derived from the above when not given)."""
    ended: np.ndarray | None = None
    """Reached the goal or failed (derived when not given)."""

    def __post_init__(self) -> None:
        if self.failed is None:
            self.failed = (self.obstacle_hit >= 0) | (self.uav_hit >= 0) | self.out_of_bounds
        if self.ended is None:
            self.ended = self.reached | self.failed


class World:
    """State of all UAVs and obstacles of one episode.

    Arrays (world frame, SI): ``position (N, 3)``, ``speed (N,)``, ``heading (N,)`` φ,
    ``gamma (N,)`` γ, ``velocity (N, 3)`` ground velocity including wind, ``goal (N, 3)``,
    ``active (N,)`` (flying, not yet ended).  ``clearance (N, n_obstacles)`` is the signed
    distance of every UAV to every obstacle at the current time: exact up to
    ``clearance_horizon`` (at least the sensing range and the reach of one step), beyond it a
    lower bound that exceeds the horizon.
    """

    def __init__(
        self,
        *,
        start: np.ndarray,
        goal: np.ndarray,
        heading: np.ndarray,
        speed: np.ndarray,
        obstacles: ObstacleField,
        limits: UavLimits,
        radius: float,
        goal_radius: float,
        bounds: tuple[np.ndarray, np.ndarray],
        wind: np.ndarray | WindModel,
        dt: float,
        link: DataLink,
        message_size: int,
        rng: np.random.Generator,
        sensing_range: float = np.inf,
        wind_rng: np.random.Generator | None = None,
        goal_velocity: np.ndarray | None = None,
        goal_steering: Steering | None = None,
        obstacle_steering: Steering | None = None,
        motion_rng: np.random.Generator | None = None,
    ) -> None:
        self.n = start.shape[0]
        self.position = np.array(start, dtype=float)
        self.goal = np.array(goal, dtype=float)
        self.goal_velocity = np.zeros((self.n, 3)) if goal_velocity is None else np.array(goal_velocity, dtype=float)
        """``(N, 3)``: each goal's velocity over the last step (moving targets; world/motion.py)."""
        self.goal_steering, self.obstacle_steering = goal_steering, obstacle_steering
        self.goal_shift = np.zeros((self.n, 3))
        """``(N, 3)``: how far each goal moved in the last step (the goal test is relative to it)."""
        if (goal_steering or obstacle_steering) and motion_rng is None:
            raise ValueError("waypoint or random-walk motion needs a random generator")
        if goal_steering is not None:
            goal_steering.reset(self.goal, self.goal_velocity, motion_rng)
        if obstacle_steering is not None:
            obstacle_steering.reset(obstacles.center, obstacles.velocity, motion_rng)
            obstacles.descriptor[:, S.OB_VELOCITY:S.OB_VELOCITY + 3] = obstacles.velocity
        self.goals_move = goal_steering is not None or bool(np.any(self.goal_velocity != 0.0))
        self.heading = np.array(heading, dtype=float)
        self.speed = np.array(speed, dtype=float)
        self.gamma = np.zeros(self.n)
        self.bank = np.zeros(self.n)
        """``(N,)``: a fixed wing's bank angle over the last step (tan φ_b = ω v / g; wings level at
        the start, 0 for rotary UAVs)."""
        self.obstacles = obstacles
        self.limits = limits
        self.radius = float(radius)
        self.goal_radius = float(goal_radius)
        self.bounds_min, self.bounds_max = (np.asarray(b, dtype=float) for b in bounds)
        if not isinstance(wind, WindModel):  # a constant wind vector
            wind = WindModel(np.asarray(wind, dtype=float), None, None, airspeed=1.0, dt=dt)
        self.wind_model = wind
        self.wind = wind.reset(self.n, self.heading, wind_rng)
        """``(N, 3)``: each UAV's wind over the coming step (apf_marl/world/wind.py)."""
        self.dt = float(dt)
        self.link = link
        self.message_size = message_size
        self.rng = rng
        self.active = np.ones(self.n, dtype=bool)
        self.message = np.zeros((self.n, message_size))
        self.command = np.zeros((self.n, 3))
        self.clock = np.zeros(1, dtype=np.int64)
        """``[steps]``: steps taken (an array, so compiled code advances it in place)."""
        self.velocity = self._ground_velocity()
        # Clearances beyond this horizon are only known to exceed it (see ObstacleField.clearance_within).
        obstacle_speed = float(np.sqrt((obstacles.velocity**2).sum(axis=1)).max()) if obstacles.n else 0.0
        step_reach = (limits.speed[1] + self.wind_model.max_speed() + obstacle_speed) * self.dt
        self.clearance_horizon = max(float(sensing_range), self.radius + 2.0 * step_reach)
        self.clearance = obstacles.clearance_within(self.position, self.clearance_horizon)
        self.separation = self._separation(np.arange(self.n))
        """``(N,)`` each UAV's centre distance to the nearest UAV that was active when the last step
        began (at the start: every UAV; inf for a lone UAV)."""
        self.link.reset()
        self._broadcast()

    @property
    def steps(self) -> int:
        """Steps taken this episode."""
        return int(self.clock[0])

    @steps.setter
    def steps(self, value: int) -> None:
        self.clock[0] = value

    @property
    def time(self) -> float:
        """Simulated time, s (steps · dt)."""
        return self.steps * self.dt

    # -- helpers -------------------------------------------------------------------------------
    def _ground_velocity(self) -> np.ndarray:
        if _jit.ENABLED:
            return compiled.ground_velocity(self.speed, self.heading, self.gamma, self.wind)
        cg = np.cos(self.gamma)
        air = self.speed[:, None] * stack_last(cg * np.cos(self.heading), cg * np.sin(self.heading), np.sin(self.gamma))
        return air + self.wind

    def _broadcast(self) -> None:
        self.link.broadcast_state(self.steps, self.position, self.velocity, self.message, self.active, self.rng)
        self.link.deliver(self.steps)

    def _separation(self, idx: np.ndarray) -> np.ndarray:
        """Each UAV's distance to the nearest other UAV of ``idx`` (the row minima of
        :meth:`pairwise_distance` over those columns; a grid walk for large swarms)."""
        if _jit.ENABLED:
            return compiled.separation(self.position, idx)
        d = self.pairwise_distance()
        keep = np.zeros(self.n, dtype=bool)
        keep[idx] = True
        return np.where(keep[None, :], d, np.inf).min(axis=1)

    def pairwise_distance(self) -> np.ndarray:
        """``(N, N)`` centre distances between UAVs now (inf on the diagonal); all pairs, on demand
        (the step itself keeps only :attr:`separation`)."""
        if self.n == 1:
            return np.full((1, 1), np.inf)
        if _jit.ENABLED:
            return compiled.pairwise_distance(self.position)
        # from the differences (exact to rounding; ‖p‖² + ‖q‖² − 2 p·q cancels far from the origin)
        rel = self.position[:, None, :] - self.position[None, :, :]
        d = np.sqrt((rel * rel).sum(axis=-1))
        np.fill_diagonal(d, np.inf)
        return d

    # -- the step ------------------------------------------------------------------------------
    def step(self, action: np.ndarray) -> StepEvents:
        """Advance one step.  ``action (N, 3 + m)`` normalised; rows of ended UAVs are ignored.

        The first three columns map to ζ = [v, ω, μ] (clipped to [-1, 1] first); the remaining m
        are the message broadcast with the UAV's next packet.
        """
        idx = np.flatnonzero(self.active)
        self._steer()
        if _jit.ENABLED:  # the whole step up to the broadcast in one kernel
            field = self.obstacles
            uav = (self.position, self.speed, self.heading, self.gamma, self.command, self.message, self.active,
                   self.bank)
            # plain tuples in the named tuples' field order (UavState, FlightLimits, ...; world/compiled.py)
            out = compiled.StepResult._make(compiled.step(
                idx, action, uav, tuple(self.limits.kernel()), tuple(field.motion), self._step_context(),
                tuple(field.geometry)))
            self.clearance, self.separation, self.velocity = out.clearance, out.separation, out.velocity
            self.wind = self.wind_model.step(self.heading)
            self.clock[0] += 1
            self._broadcast()
            return StepEvents(out.reached, out.obstacle_hit, out.uav_hit, out.out_of_bounds, out.failed, out.ended)
        command = command_from_action(action[idx, :3], self.limits)
        p0 = self.position[idx]
        pos, speed, heading, gamma, bank = integrate(
            p0, self.speed[idx], self.heading[idx], self.gamma[idx],
            command, self.limits, self.wind[idx], self.dt, self.bank[idx],
        )
        self.position[idx], self.speed[idx], self.heading[idx], self.gamma[idx] = pos, speed, heading, gamma
        self.bank[idx] = bank
        self.command[idx] = command
        if self.message_size:
            self.message[idx] = clip(action[idx, 3:], -1.0, 1.0)
        obstacle_start = self.obstacles.center.copy() if self.obstacles.moving else None
        self.obstacles.advance(self.dt, self.bounds_min, self.bounds_max)
        self.clearance = self.obstacles.clearance_within(self.position, self.clearance_horizon)
        distance = self.pairwise_distance()
        self.separation = np.where(self.active[None, :], distance, np.inf).min(axis=1)
        events = self._detect(idx, p0, pos, obstacle_start, distance)
        self.active[idx] &= ~events.ended[idx]
        self.velocity = self._ground_velocity()  # over the step just flown, in its wind
        self.wind = self.wind_model.step(self.heading)
        self.clock[0] += 1
        self._broadcast()
        return events

    def _steer(self) -> None:
        """Before a step: the steered obstacles' velocities, then the goals' move (world/motion.py)."""
        field = self.obstacles
        if self.obstacle_steering is not None:
            self.obstacle_steering.update(field.center, field.velocity, self.dt)
            field.descriptor[:, S.OB_VELOCITY:S.OB_VELOCITY + 3] = field.velocity
        if self.goals_move:
            if self.goal_steering is not None:
                self.goal_steering.update(self.goal, self.goal_velocity, self.dt)
            start = self.goal.copy()
            moved, velocity = reflect(self.goal + self.goal_velocity * self.dt, self.goal_velocity,
                                      np.zeros((1, 3)), self.bounds_min, self.bounds_max)
            self.goal[:] = moved
            self.goal_velocity[:] = velocity
            self.goal_shift = self.goal - start

    def _step_context(self) -> tuple:
        """A :class:`~apf_marl.world.compiled.StepContext`'s fields as the kernels take them (a plain tuple)."""
        return (self.dt, self.wind, self.bounds_min, self.bounds_max, self.goal, self.goal_shift, self.goal_radius,
                self.radius,
                self.clearance_horizon)

    def _detect(
        self, idx: np.ndarray, a: np.ndarray, b: np.ndarray, obstacle_start: np.ndarray | None,
        distance: np.ndarray,
    ) -> StepEvents:
        """Events along each active UAV's segment a → b (rows of ``idx``); cheap bounds first.
        ``distance``: :meth:`pairwise_distance` after the move."""
        if _jit.ENABLED:
            shift, l_obs = self._obstacle_shift(obstacle_start)
            return StepEvents(*compiled.events(idx, a, b, self.clearance, shift, l_obs, obstacle_start is not None,
                                               self.position, self._step_context(), tuple(self.obstacles.geometry)))
        n = self.n
        s_goal = np.full(n, NO_EVENT)
        hit_uav = np.full(n, -1)
        move = b - a
        s_fail = np.full(n, NO_EVENT)
        hit_obs = np.full(n, -1)
        out = np.zeros(n, dtype=bool)
        length = np.sqrt((move * move).sum(axis=1))
        # goal, relative to it (it moved by goal_shift): the distance along the segment is at
        # least the end distance minus the relative step length
        to_goal = b - self.goal[idx]
        rel_move = move - self.goal_shift[idx]
        near = np.sqrt((to_goal * to_goal).sum(axis=1)) - np.sqrt((rel_move * rel_move).sum(axis=1)) <= self.goal_radius
        # leaving the (convex) bounds: only a segment whose end is outside can
        outside = ((b < self.bounds_min) | (b > self.bounds_max)).any(axis=1)
        if outside.any():
            s_out = self._exit_parameter(a[outside], b[outside])
            s_fail[idx[outside]] = s_out
            out[idx[outside]] = True
        if self.obstacles.n:
            s_obs, which = self._swept_obstacles(idx, a, b, length, obstacle_start)
            first = s_obs < s_fail[idx]
            if first.any():
                rows = idx[first]
                s_fail[rows], hit_obs[rows], out[rows] = s_obs[first], which[first], False
        if near.any():
            rows = idx[near]
            start = self.goal[rows] - self.goal_shift[rows]
            s_goal[rows] = first_entry(a[near] - start, rel_move[near], self.goal_radius)
        if idx.size > 1:
            s_uav, other = self._swept_uavs(idx, a, move, length, distance)
            first = s_uav < s_fail[idx]
            if first.any():
                rows = idx[first]
                s_fail[rows], hit_uav[rows], out[rows], hit_obs[rows] = s_uav[first], other[first], False, -1
        reached = np.isfinite(s_goal) & (s_goal < s_fail)
        failed = np.isfinite(s_fail) & ~reached
        return StepEvents(
            reached,
            np.where(failed, hit_obs, -1),
            np.where(failed, hit_uav, -1),
            out & failed,
        )

    def _obstacle_shift(self, obstacle_start: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """Each obstacle's displacement over the step and its length (zeros when none moves)."""
        if obstacle_start is None:
            return np.zeros((self.obstacles.n, 3)), np.zeros(self.obstacles.n)
        shift = self.obstacles.center - obstacle_start
        return shift, np.sqrt((shift * shift).sum(axis=1))

    def _exit_parameter(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """First s at which the segments a → b (end outside) leave the world box."""
        d = b - a
        with np.errstate(divide="ignore", invalid="ignore"):
            s_hi = np.where(b > self.bounds_max, (self.bounds_max - a) / d, NO_EVENT)
            s_lo = np.where(b < self.bounds_min, (self.bounds_min - a) / d, NO_EVENT)
        return clip(np.minimum(s_hi, s_lo).min(axis=1), 0.0, 1.0)

    def _swept_obstacles(
        self,
        idx: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
        length: np.ndarray,
        obstacle_start: np.ndarray | None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Earliest sampled s with clearance < radius along each UAV's step, and the obstacle.

        Broad phase: clearance is 1-Lipschitz in the relative displacement, so only pairs whose
        end clearance is within radius + |Δp_uav| + |Δp_obstacle| are sampled.  Samples are spaced
        at most radius / 2 apart along the relative path, so any path that enters an obstacle,
        however thin, is caught.
        """
        r = self.radius
        end = self.clearance[idx]
        moving = obstacle_start is not None
        shift, l_obs = self._obstacle_shift(obstacle_start)
        if moving:
            cand_u, cand_o = np.nonzero(end - length[:, None] - l_obs[None, :] < r)
        else:
            cand_u, cand_o = np.nonzero(end - length[:, None] < r)
        s_hit = np.full(idx.size, NO_EVENT)
        obstacle = np.full(idx.size, -1)
        if cand_u.size == 0:
            return s_hit, obstacle
        n_samples = max(2, int(math.ceil((length[cand_u] + l_obs[cand_o]).max() / (0.5 * r))) + 1)
        s = np.linspace(0.0, 1.0, n_samples)
        # Relative path in the frame of the obstacle's end position.
        pts = (
            a[cand_u, None, :]
            + s[None, :, None] * (b - a)[cand_u, None, :]
            + (1.0 - s)[None, :, None] * shift[cand_o, None, :]
        )
        dist = self.obstacles.pair_distance(pts.reshape(-1, 3), np.repeat(cand_o, n_samples))
        dist = dist.reshape(cand_u.size, n_samples)
        inside = dist < r
        first = np.where(inside.any(axis=1), s[np.argmax(inside, axis=1)], NO_EVENT)
        for k in np.lexsort((-cand_o, -first)):  # latest first, so the earliest (lowest id) wins
            if np.isfinite(first[k]):
                s_hit[cand_u[k]] = first[k]
                obstacle[cand_u[k]] = cand_o[k]
        return s_hit, obstacle

    def _swept_uavs(
        self, idx: np.ndarray, a: np.ndarray, move: np.ndarray, length: np.ndarray, distance: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Earliest s with centre distance < 2·radius for each active UAV, and the UAV hit.

        Exact for the linear relative motion over the step; broad phase on end distances.
        """
        reach = 2.0 * self.radius
        end = distance if idx.size == self.n else distance[np.ix_(idx, idx)]
        ci, cj = np.nonzero(end < reach + 2.0 * length.max())
        keep = (ci < cj) & (end[ci, cj] < reach + length[ci] + length[cj])
        ci, cj = ci[keep], cj[keep]
        s_hit = np.full(idx.size, NO_EVENT)
        other = np.full(idx.size, -1)
        if ci.size == 0:
            return s_hit, other
        s = first_entry(a[cj] - a[ci], move[cj] - move[ci], reach)
        for k in np.argsort(-s, kind="stable"):  # earliest last, so it wins
            if np.isfinite(s[k]):
                i, j = ci[k], cj[k]
                if s[k] <= s_hit[i]:
                    s_hit[i], other[i] = s[k], idx[j]
                if s[k] <= s_hit[j]:
                    s_hit[j], other[j] = s[k], idx[i]
        return s_hit, other
