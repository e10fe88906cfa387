"""One compiled call that steps many worlds: :func:`step_worlds`, the kernel of
:class:`~apf_marl.environment.vector.UavSwarmVectorEnv`.

For each env it runs what :meth:`UavSwarmEnv.advance` runs with the kernels on — the world
step (:func:`apf_marl.world.compiled.step`), the data link's broadcast and delivery
(:meth:`DataLink.broadcast_state`, ``_send``, ``deliver``), the goal distances and rewards
(:func:`apf_marl.environment.compiled.step_outcome`) and the observations
(:func:`apf_marl.environment.compiled.observations`) — calling the same kernels, so every
number is the one the single env computes (``tests/test_vector.py`` checks bit for bit).  The
envs run in parallel threads (numba's ``prange``).

Each env is one :class:`VectorSlot`, built by :func:`slot_of` from its ``World``, whose arrays
it shares: the kernel updates the world in place.  Worlds whose step needs Python (gusts or
turbulence, moving goals, waypoint or random-walk obstacles, a link range) are not given here;
the vector env steps them with ``advance``.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from apf_marl._jit import AVAILABLE, njit, prange
from apf_marl.environment.compiled import (
    LinkView, ObstacleView, OwnState, SlotSettings, observations, step_outcome,
)
from apf_marl.world.compiled import broadcast_live, broadcast_mask, deliver_packets, queue_packets, step

__all__ = ["VectorSlot", "VectorOutput", "eligible", "loss_draw_array", "replace_slot", "slot_list", "slot_of",
           "step_worlds"]

CODE_GOAL, CODE_OBSTACLE, CODE_UAV, CODE_OUT = 1, 2, 3, 4  # parallel.EVENT_CODES


class VectorSlot(NamedTuple):
    """One env's arrays and settings as :func:`step_worlds` reads them (``slot_of``); nested
    plain tuples in the field orders of the world kernels' named tuples."""

    uav: tuple  # compiled.UavState
    limits: tuple  # compiled.FlightLimits
    motion: tuple  # compiled.ObstacleMotion
    ctx: tuple  # compiled.StepContext
    geometry: tuple  # compiled.ObstacleGeometry
    world_out: tuple  # (clearance (N, M), separation (N,), velocity (N, 3)): the world's arrays, overwritten
    clock: np.ndarray  # (1,) the world's step count
    link: tuple  # (ring, pair_step, live_until, sending, pending_mask, pending_step, counters, drop_draw)
    link_settings: tuple  # (delay_steps, history, max_age_steps, dt, drop)
    observe: tuple  # (n_neighbors, n_obstacles, has_obstacles, sensing_range, low, high, goal_velocity)
    outcome: tuple  # (d_prev (N,), max_steps, progress_scale, ChargeZones, RewardWeights)


class VectorOutput(NamedTuple):
    """What :func:`step_worlds` fills, ``(B, N, …)``: rows of slots not alive before the step are 0."""

    observation: np.ndarray  # (B, N, D) float32
    reward: np.ndarray  # (B, N)
    terminated: np.ndarray  # (B, N) bool
    truncated: np.ndarray  # (B, N) bool
    event_code: np.ndarray  # (B, N) int64
    collided_with: np.ndarray  # (B, N) int64, −1
    distance_to_goal: np.ndarray  # (B, N)
    min_separation: np.ndarray  # (B, N)


def eligible(env: Any) -> bool:
    """Whether ``env``'s current world steps entirely in compiled code (module doc)."""
    w = env.world
    return (w.wind_model.steady and not w.goals_move and w.obstacle_steering is None and w.link.range is None
            and all(a.flags.c_contiguous for a in (w.position, w.clearance, w.separation, w.velocity,
                                                   w.obstacles.descriptor, w.obstacles.center)))


def loss_draw_array(env: Any) -> np.ndarray:
    """The array a lossy link's per-pair draws of a step are written into before the compiled step
    (``(N, N)``; ``(0, 0)`` for a lossless link), handed to :func:`slot_of`."""
    n = env.world.n
    return np.ones((n, n) if env.world.link.drop > 0.0 else (0, 0), dtype=np.float32)


def slot_of(env: Any, drop_draw: np.ndarray) -> tuple:
    """The :class:`VectorSlot` of ``env``'s current world, as the plain tuple the kernel takes;
    ``drop_draw`` (:func:`loss_draw_array`) is where the caller writes the step's loss draws."""
    w, s, link = env.world, env.scenario, env.world.link
    low, high = env.layout._clip_bounds
    return (
        (w.position, w.speed, w.heading, w.gamma, w.command, w.message, w.active, w.bank),
        tuple(w.limits.kernel()),
        tuple(w.obstacles.motion),
        w._step_context(),
        tuple(w.obstacles.geometry),
        (w.clearance, w.separation, w.velocity),
        w.clock,
        (link._ring, link.pair_step, link.live_until, link.sending, link.pending_mask, link.pending_step,
         link.counters, drop_draw),
        (link.delay_steps, link.history, link.max_age_steps, link.dt, link.drop),
        (env.layout.n_neighbors, env.layout.n_obstacles, w.obstacles.n > 0, float(s.uav.sensing_range), low, high,
         w.goal_velocity),
        (env._goal_distance, s.max_steps, s.uav.speed[1] * s.dt, env._charge_zones, env._reward_weights),
    )


if AVAILABLE:
    from numba.typed import List as _List
else:  # pragma: no cover
    _List = list


@njit
def _new_list(first):
    out = _List()
    out.append(first)
    return out


@njit
def _append(slots, slot):
    slots.append(slot)


@njit
def replace_slot(slots, k, slot):
    """``slots[k] = slot`` in compiled code (cached on disk, unlike the typed list's own methods,
    which numba compiles anew in every process)."""
    slots[k] = slot


def slot_list(slots: list) -> Any:
    """The typed list :func:`step_worlds` takes, of the plain-tuple ``slots``."""
    out = _new_list(slots[0])
    for s in slots[1:]:
        _append(out, s)
    return out


@njit
def _step_one(slot, action, alive, out_obs, out_reward, out_term, out_trunc, out_code, out_other, out_dist, out_sep):
    """Env ``slot``'s step (module doc); the output rows are this env's."""
    uav, limits, motion, ctx, geometry, world_out, clock, link, link_settings, observe, outcome = slot
    position, speed, heading, gamma, command, message, active, bank = uav
    n = position.shape[0]
    was_active = active.copy()
    count = 0
    for i in range(n):
        count += active[i]
    idx = np.empty(count, dtype=np.int64)
    k = 0
    for i in range(n):
        if active[i]:
            idx[k] = i
            k += 1
    heading_before = heading.copy()
    # World.step: the kernel, then the kept arrays, the clock and the broadcast
    res = step(idx, action, uav, limits, motion, ctx, geometry)
    clearance, separation, velocity = world_out
    clearance[:] = res[0]
    separation[:] = res[1]
    velocity[:] = res[8]
    reached, obstacle_hit, uav_hit, failed, ended = res[2], res[3], res[4], res[6], res[7]
    clock[0] += 1
    now = clock[0]
    ring, pair_step, live_until, sending, pending_mask, pending_step, counters, drop_draw = link
    delay_steps, history, max_age_steps, link_dt, drop = link_settings
    if pair_step.shape[0]:
        mask, attempted = broadcast_mask(ring, now % history, position, velocity, message, active)
    else:  # a uniform link (DataLink.broadcast_state): UAVs only ever stop sending here
        revived, attempted = broadcast_live(ring, now % history, position, velocity, message, active, live_until,
                                            sending, now)
        if revived:
            raise RuntimeError("a UAV that had ended sent again")
        mask = pending_mask[0]
    queue_packets(pending_mask, pending_step, counters, mask, attempted, now, drop, drop_draw)  # DataLink._send
    deliver_packets(pending_mask, pending_step, counters, pair_step, delay_steps, now)  # DataLink.deliver
    # UavSwarmEnv.advance: outcome, then the observations
    d_prev, max_steps, progress_scale, zones, weights = outcome
    goal = ctx[4]
    d_now, min_sep, rewards = step_outcome(goal, position, separation, clearance, d_prev, action, reached, failed,
                                           progress_scale, zones, weights, heading_before, heading, speed)
    d_prev[:] = d_now
    n_neighbors, n_obstacles, has_obstacles, sensing_range, low, high, goal_velocity = observe
    obs = observations(OwnState(position, velocity, speed, heading, gamma, goal, goal_velocity),
                       LinkView(ring, pair_step, live_until, counters[0], history, now, max_age_steps, link_dt),
                       SlotSettings(n_neighbors, n_obstacles, sensing_range, low, high),
                       ObstacleView(has_obstacles, clearance, motion[3]))
    truncated = now >= max_steps
    for i in range(n):
        live = was_active[i]
        out_dist[i] = d_now[i]
        out_sep[i] = min_sep[i]
        if not live:
            continue
        for f in range(obs.shape[1]):
            out_obs[i, f] = obs[i, f]
        out_reward[i] = rewards[i]
        out_term[i] = ended[i]
        out_trunc[i] = truncated
        alive[i] = not (ended[i] or truncated)
        if ended[i]:
            if reached[i]:
                out_code[i] = CODE_GOAL
            elif obstacle_hit[i] >= 0:
                out_code[i], out_other[i] = CODE_OBSTACLE, obstacle_hit[i]
            elif uav_hit[i] >= 0:
                out_code[i], out_other[i] = CODE_UAV, uav_hit[i]
            else:
                out_code[i] = CODE_OUT


@njit(parallel=True)
def step_worlds(slots, rows, actions, alive, obs, reward, term, trunc, code, other, dist, sep):
    """Step the envs ``rows`` (indices into the ``(B, …)`` arrays) whose slots are ``slots``
    (a typed list, ``slots[k]`` env ``rows[k]``'s) with ``actions (B, N, 3 + m)`` (clipped; rows of
    slots not alive zero), updating ``alive (B, N)`` and filling the outputs in place."""
    for j in prange(rows.shape[0]):
        k = np.int64(j)
        b = rows[k]
        _step_one(slots[k], actions[b], alive[b], obs[b], reward[b], term[b], trunc[b], code[b], other[b], dist[b],
                  sep[b])
