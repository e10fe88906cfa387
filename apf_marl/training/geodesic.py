"""Progress measured along the way around the obstacles: a training reward option.

The env's progress reward is the step's reduction of the straight-line goal distance.  That
distance has the same local minima as an attractive potential: at the bottom of a U-shape whose
base lies between the UAV and its goal, every way out first increases it, so a learner is paid
to stay (the stalls of ``baselines/rl``'s PPO policies are mostly there).  ``progress_reward:
geodesic`` (:class:`~apf_marl.training.config.TrainConfig`) swaps it for the reduction of the
*geodesic* distance Φ — the shortest path to the goal that keeps L_safe from every obstacle —
which has no such minimum: backing out of a U is progress.

Both are potentials, so the episode's progress reward sums to Φ(start) − Φ(end) whatever the
path; only which steps are paid changes (Ng, Harada & Russell 1999, potential-based shaping).
The policy's inputs are unchanged and the evaluation never sees Φ: it is privileged training
information, known because a training field is generated.

Φ is computed on a horizontal grid at the goal's altitude (the training fields' obstacles rise
from the ground far above the flight band, so their cross-section there is what a UAV must go
around): a cell is blocked when its centre is closer than L_safe + half a cell diagonal to an
obstacle, and Φ is the shortest path over the free cells with the 16 moves of a knight's
neighbourhood (scipy's Dijkstra; at most 2.7 % longer than the straight line in the open),
from a source joined to the cells around the goal by their exact distances.  Between cell
centres Φ is interpolated bilinearly (and within two cells of the goal it becomes the straight
line); a blocked or unreachable cell takes its nearest reachable
cell's value plus the distance to it; the altitude difference adds in quadrature.

``progress_reward: geodesic_climb`` also respects the flight-path-angle bound γ_max of the UAV
(``uav.flight_path_angle``): a UAV whose horizontal way to the goal is h and whose altitude
difference is Δz cannot fly less than |Δz| / sin γ_max, so Φ = max(√(h² + Δz²), |Δz| / sin γ_max)
(the shortest path of a point that climbs at most at γ_max and turns freely: the straight line
when it is shallow enough, else a climbing spiral of that length).  Under the quadrature alone a
UAV close beside its goal and far above or below it is paid little for the spiral to its altitude
(a third of its length in the case ``tests/test_geodesic.py`` checks); under the bound, each metre
of the spiral at γ_max is a metre of progress.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

__all__ = ["PROGRESS_REWARDS", "GeodesicField", "GeodesicProgress", "geodesic_distance"]

PROGRESS_REWARDS = ("euclidean", "geodesic", "geodesic_climb")
"""``progress_reward`` values: the env's straight-line progress, the geodesic one, or the
geodesic one that respects the flight-path-angle bound (module doc)."""

CELL = 10.0
"""m: the grid's cell side."""

_MOVES = ((1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (1, 2), (2, -1), (1, -2))
"""Half of the 16-neighbourhood (each move also runs backwards)."""


@lru_cache(maxsize=4)
def _grid_edges(nx: int, ny: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every edge of the 16-neighbourhood grid graph, both ways: (tails, heads, lengths in cells)."""
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    tails, heads, lengths = [], [], []
    for dx, dy in _MOVES:
        jx, jy = ix + dx, iy + dy
        inside = (jx >= 0) & (jx < nx) & (jy >= 0) & (jy < ny)
        a, b = (ix * ny + iy)[inside], (jx * ny + jy)[inside]
        tails += [a, b]
        heads += [b, a]
        lengths += [np.full(a.size, np.hypot(dx, dy))] * 2
    return np.concatenate(tails), np.concatenate(heads), np.concatenate(lengths)


class GeodesicField:
    """Φ(p): the length of the shortest path from p to ``goal`` that keeps ``margin`` from every
    obstacle of ``obstacles`` (an :class:`~apf_marl.world.obstacles.ObstacleField`), over the
    field's horizontal extent ``[low, high]`` (module doc)."""

    def __init__(self, obstacles: Any, low: np.ndarray, high: np.ndarray, goal: np.ndarray, margin: float,
                 cell: float = CELL) -> None:
        from scipy import ndimage
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import dijkstra

        self.low = np.asarray(low, dtype=float)[:2]
        self.cell = float(cell)
        self.goal = np.asarray(goal, dtype=float)
        extent = np.asarray(high, dtype=float)[:2] - self.low
        nx, ny = (int(max(2, np.ceil(e / self.cell))) for e in extent)
        ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
        centres = np.stack([self.low[0] + (ix.ravel() + 0.5) * self.cell, self.low[1] + (iy.ravel() + 0.5) * self.cell,
                            np.full(ix.size, self.goal[2])], axis=1)
        reach = float(margin) + self.cell * np.sqrt(0.5)
        if obstacles.n:
            clearance = obstacles.clearance_within(centres, reach).min(axis=1)
        else:
            clearance = np.full(ix.size, np.inf)
        to_goal = np.hypot(centres[:, 0] - self.goal[0], centres[:, 1] - self.goal[1])
        source = (to_goal <= 2 * self.cell) & (clearance > 0.0)  # ≥ 20 m from any surface on the training fields
        free = (clearance >= reach) | source
        tails, heads, lengths = _grid_edges(nx, ny)
        keep = free[tails] & free[heads]
        n = ix.size
        joined = np.flatnonzero(source)
        graph = csr_matrix((np.concatenate([lengths[keep] * self.cell, to_goal[joined]]),
                            (np.concatenate([tails[keep], np.full(joined.size, n)]),
                             np.concatenate([heads[keep], joined]))), shape=(n + 1, n + 1))
        if joined.size:
            distance = dijkstra(graph, directed=True, indices=n)[:n]
        else:  # no cell near the goal outside an obstacle: the straight line (not met on the training fields)
            distance = to_goal.copy()
        reached = np.isfinite(distance)
        if not reached.any():
            distance, reached = to_goal.copy(), np.ones(n, dtype=bool)
        grid = distance.reshape(nx, ny)
        gap, (jx, jy) = ndimage.distance_transform_edt(~reached.reshape(nx, ny), return_indices=True)
        self.table = grid[jx, jy] + gap * self.cell
        """``(nx, ny)``: Φ at the cell centres at the goal's altitude (blocked cells filled)."""

    def __call__(self, points: np.ndarray, climb: tuple[float, float] | None = None) -> np.ndarray:
        """Φ of ``points (K, 3)``, metres (``climb``: as in :func:`geodesic_distance`)."""
        return geodesic_distance(self.table[None], self.low, self.cell, self.goal[None], points[None], climb)[0]


def geodesic_distance(tables: np.ndarray, low: np.ndarray, cell: float, goals: np.ndarray,
                      points: np.ndarray, climb: tuple[float, float] | None = None) -> np.ndarray:
    """Φ of ``points (S, K, 3)`` on the tables ``(S, nx, ny)`` of the goals ``(S, 3)`` (one
    table per row s): bilinear between cell centres, clamped at the edges, blended into the
    straight line from two cells to one cell from the goal, with the altitude difference in
    quadrature; ``climb`` = (γ_min, γ_max), the flight-path-angle bounds in rad, makes it at
    least |Δz| / sin γ_max for a goal above and |Δz| / sin |γ_min| for one below (module doc)."""
    s, nx, ny = tables.shape
    u = np.clip((points[..., 0] - low[0]) / cell - 0.5, 0.0, nx - 1.0)
    v = np.clip((points[..., 1] - low[1]) / cell - 0.5, 0.0, ny - 1.0)
    i0 = np.minimum(u.astype(np.int64), nx - 2)
    j0 = np.minimum(v.astype(np.int64), ny - 2)
    fu, fv = u - i0, v - j0
    row = np.arange(s)[:, None]
    horizontal = ((1 - fu) * (1 - fv) * tables[row, i0, j0] + fu * (1 - fv) * tables[row, i0 + 1, j0]
                  + (1 - fu) * fv * tables[row, i0, j0 + 1] + fu * fv * tables[row, i0 + 1, j0 + 1])
    # the bilinear cone is blunt at its apex: within two cells of the goal, hand over to the
    # straight line (the source's cells are free, so it is the way there)
    straight = np.hypot(points[..., 0] - goals[:, None, 0], points[..., 1] - goals[:, None, 1])
    w = np.clip(straight / cell - 1.0, 0.0, 1.0)
    rise = goals[:, None, 2] - points[..., 2]
    distance = np.hypot(w * horizontal + (1 - w) * straight, rise)
    if climb is None:
        return distance
    steepest = np.where(rise > 0, np.sin(climb[1]), np.sin(-climb[0]))
    return np.maximum(distance, np.abs(rise) / steepest)


class GeodesicProgress:
    """The reward correction of ``progress_reward: geodesic`` for a vector env of ``B`` worlds
    of ``N`` UAVs: w_p · [(Φ_prev − Φ_now) − (d_prev − d_now)] / (v_max·dt) per live slot, which
    turns the env's straight-line progress term into the geodesic one (module doc);
    ``climb_limited``: the Φ of ``geodesic_climb``; ``margin``: the clearance Φ's paths keep
    (None: the scenario's L_safe).

    A slot's last step keeps the straight-line term (its world may have been reset by then)."""

    def __init__(self, vector_env: Any, climb_limited: bool = False, margin: float | None = None) -> None:
        s = vector_env.scenario
        lo, hi = s.uav.flight_path_angle
        if climb_limited and not (lo < 0.0 < hi):
            raise ValueError("progress_reward: geodesic_climb needs uav.flight_path_angle to allow both climbing "
                             f"and descending, got {[lo, hi]}")
        self.climb = (float(lo), float(hi)) if climb_limited else None
        self.vec = vector_env
        self.scale = s.rewards.progress / (s.uav.speed[1] * s.dt)
        if margin is not None and not margin >= 0.0:
            raise ValueError(f"geodesic margin must be >= 0 m, got {margin!r}")
        self.margin = s.uav.safe_distance if margin is None else float(margin)
        b, n = vector_env.num_envs, vector_env.n_agents
        self.low = np.asarray(s.bounds.min, dtype=float)[:2]
        self.tables: np.ndarray | None = None
        self.goals = np.zeros((b, n, 3))
        self.geodesic = np.zeros((b, n))
        self.straight = np.zeros((b, n))

    def _positions(self) -> np.ndarray:
        return np.stack([e.world.position for e in self.vec.envs])

    def _distances(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        b, n, _ = positions.shape
        flat = positions.reshape(b * n, 1, 3)
        geodesic = geodesic_distance(self.tables, self.low, CELL, self.goals.reshape(b * n, 3), flat,
                                     self.climb).reshape(b, n)
        straight = np.linalg.norm(self.goals - positions, axis=-1)
        return geodesic, straight

    def start(self, envs: np.ndarray) -> None:
        """Build the fields of the worlds ``envs`` (just reset) and their starting distances."""
        s = self.vec.scenario
        for e in envs.tolist():
            world = self.vec.envs[e].world
            if world.goals_move or world.obstacles.moving:
                raise ValueError("progress_reward: geodesic needs static goals and obstacles; "
                                 f"scenario {s.name!r} moves them (use progress_reward: euclidean)")
            fields = [GeodesicField(world.obstacles, s.bounds.min, s.bounds.max, g, self.margin)
                      for g in world.goal]
            if self.tables is None:
                nx, ny = fields[0].table.shape
                self.tables = np.zeros((self.vec.num_envs * self.vec.n_agents, nx, ny))
            n = self.vec.n_agents
            for i, f in enumerate(fields):
                self.tables[e * n + i] = f.table
            self.goals[e] = world.goal
        geodesic, straight = self._distances(self._positions())
        self.geodesic[envs], self.straight[envs] = geodesic[envs], straight[envs]

    def correction(self, live: np.ndarray, reset: np.ndarray) -> np.ndarray:
        """``(B, N)``: the correction of this step's rewards for the slots ``live`` before and
        after it (0 elsewhere), then the fields of the worlds ``reset`` in the step rebuilt."""
        geodesic, straight = self._distances(self._positions())
        out = np.where(live, self.scale * ((self.geodesic - geodesic) - (self.straight - straight)), 0.0)
        self.geodesic, self.straight = geodesic, straight
        if reset.any():
            self.start(np.flatnonzero(reset))
        return out
