"""A uniform grid over the horizontal plane, for the UAV–UAV queries of large swarms.

The world's neighbour selection, nearest separations and UAV–UAV contact tests ask, for every
UAV, about the other UAVs; all-pairs loops cost N² and dominate a step from a few hundred UAVs
on.  This module bins points into square cells (a counting sort, O(N + cells)) and answers the
three queries from the cells around each UAV:

- :func:`nearest_distance` — each point's distance to the nearest other point of a subset;
- :func:`close_pairs` — every pair closer than a radius, in row-major order;
- the cell walk of :func:`apf_marl.world.compiled.neighbor_block_grid` (k nearest by a
  per-pair distance known to lie within a bound of the grid's points).

Every answer equals the all-pairs loop's bit for bit: the same distances are formed from the
same coordinates, and a search ends only when every point not yet visited is provably farther
than what it has (cells are walked in square rings; a point outside ring ρ is at least ρ·h
away horizontally, h the cell size).  Only the horizontal coordinates place points, so the
bounds hold in 3D too.

Why not scipy's KD-tree: the step is one compiled kernel (world/compiled.py), which cannot call
into scipy; a grid is a few loops in numba and as fast for points spread over a field.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from apf_marl._jit import njit

__all__ = ["CellGrid", "build", "cell_of", "close_pairs", "first_ring", "nearest_distance", "ring_bound", "ring_covers",
           "ring_cells"]

_TOLERANCE = 1e-6
"""m: slack on every "provably farther" test, far above the rounding of a cell index."""


class CellGrid(NamedTuple):
    """Points binned into ``nx × ny`` square cells of side ``h`` from the corner ``(x0, y0)``:
    the points of cell c are ``order[start[c]:start[c + 1]]`` (cell c = ix · ny + iy)."""

    x0: float
    y0: float
    h: float
    nx: int
    ny: int
    start: np.ndarray  # (nx·ny + 1,) int64
    order: np.ndarray  # (count,) int64 point indices, by cell


@njit
def build(x, y, use, cell):
    """Bin the points ``(x[i], y[i])`` with ``use[i]`` into cells of side at least ``cell``
    (widened so that there are at most about 2 cells per point).  Returns a :class:`CellGrid`'s
    fields as a plain tuple."""
    n = x.shape[0]
    count = 0
    x0, y0, x1, y1 = np.inf, np.inf, -np.inf, -np.inf
    for i in range(n):
        if use[i]:
            count += 1
            x0, x1 = min(x0, x[i]), max(x1, x[i])
            y0, y1 = min(y0, y[i]), max(y1, y[i])
    if count == 0:
        return 0.0, 0.0, 1.0, 1, 1, np.zeros(2, dtype=np.int64), np.zeros(0, dtype=np.int64)
    h = max(cell, 1e-3)
    span = max(x1 - x0, y1 - y0, 0.0)
    h = max(h, span / math.sqrt(2.0 * count + 1.0))  # at most ~2 cells per point
    nx = int((x1 - x0) / h) + 1
    ny = int((y1 - y0) / h) + 1
    cells = np.empty(n, dtype=np.int64)
    start = np.zeros(nx * ny + 1, dtype=np.int64)
    for i in range(n):
        if use[i]:
            ix = min(int((x[i] - x0) / h), nx - 1)
            iy = min(int((y[i] - y0) / h), ny - 1)
            cells[i] = ix * ny + iy
            start[cells[i] + 1] += 1
    for c in range(nx * ny):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(count, dtype=np.int64)
    for i in range(n):
        if use[i]:
            order[fill[cells[i]]] = i
            fill[cells[i]] += 1
    return x0, y0, h, nx, ny, start, order


@njit(inline="always")
def cell_of(grid, px, py):
    """The (unclamped) cell coordinates of a point, possibly outside the grid."""
    return int(math.floor((px - grid.x0) / grid.h)), int(math.floor((py - grid.y0) / grid.h))


@njit(inline="always")
def ring_covers(grid, ix, iy, rho):
    """Whether the square of cells within ``rho`` of (ix, iy) holds the whole grid."""
    return ix - rho <= 0 and iy - rho <= 0 and ix + rho >= grid.nx - 1 and iy + rho >= grid.ny - 1


@njit(inline="always")
def first_ring(grid, ix, iy):
    """The first ring around (ix, iy) that reaches into the grid (0 for a cell of the grid)."""
    return max(0, -ix, ix - grid.nx + 1, -iy, iy - grid.ny + 1)


@njit(inline="always")
def ring_bound(grid, rho):
    """A lower bound on the horizontal distance from a point in cell (ix, iy) to any point in a
    cell more than ``rho`` rings away."""
    return rho * grid.h - _TOLERANCE


@njit
def ring_cells(grid, ix, iy, rho):
    """The cells of ring ``rho`` around (ix, iy) inside the grid (ring 0: the cell itself)."""
    out = np.empty(max(1, 8 * rho), dtype=np.int64)
    m = 0
    for cx in range(ix - rho, ix + rho + 1):
        if cx < 0 or cx >= grid.nx:
            continue
        edge = cx == ix - rho or cx == ix + rho
        step = 1 if edge else 2 * rho
        cy = iy - rho
        while cy <= iy + rho:
            if 0 <= cy < grid.ny:
                out[m] = cx * grid.ny + cy
                m += 1
            cy += step
    return out[:m]


@njit(inline="always")
def centre_distance(position, i, j):
    """UAV i to UAV j, i < j: the coordinates differenced lower index first, as
    :func:`apf_marl.world.compiled.pairwise_distance` forms them (every query here and there)."""
    dx = position[i, 0] - position[j, 0]
    dy = position[i, 1] - position[j, 1]
    dz = position[i, 2] - position[j, 2]
    return math.sqrt(dx * dx + dy * dy + dz * dz)


@njit
def nearest_distance(position, use):
    """Each point's distance to the nearest other point ``j`` with ``use[j]`` (inf if none):
    ``min_j sqrt(Σ (p_i − p_j)²)`` with the coordinates differenced lower index first, as
    :func:`apf_marl.world.compiled.pairwise_distance` forms them."""
    n = position.shape[0]
    grid = CellGrid(*build(position[:, 0], position[:, 1], use, 1.0))
    out = np.full(n, np.inf)
    if grid.order.shape[0] == 0:
        return out
    for i in range(n):
        ix, iy = cell_of(grid, position[i, 0], position[i, 1])
        best = np.inf
        rho = first_ring(grid, ix, iy)
        while True:
            for c in ring_cells(grid, ix, iy, rho):
                for t in range(grid.start[c], grid.start[c + 1]):
                    j = grid.order[t]
                    if j == i:
                        continue
                    d = centre_distance(position, min(i, j), max(i, j))
                    if d < best:
                        best = d
            if best < ring_bound(grid, rho) or ring_covers(grid, ix, iy, rho):
                break
            rho += 1
        out[i] = best
    return out


@njit
def close_pairs(position, idx, radius):
    """Pairs (r, s), r < s, of rows of ``idx`` (ascending UAV indices) whose UAVs are closer than
    ``radius`` — in the row-major order of an all-pairs loop over ``idx`` — and their distances
    (formed as :func:`apf_marl.world.compiled.pairwise_distance` does): ``(rows (P, 2), d (P,))``."""
    n, m = position.shape[0], idx.shape[0]
    use = np.zeros(n, dtype=np.bool_)
    row = np.full(n, -1, dtype=np.int64)
    for r in range(m):
        use[idx[r]] = True
        row[idx[r]] = r
    # cells a little wider than the radius: a pair closer than it is never two cells apart,
    # whatever the rounding of a cell index
    grid = CellGrid(*build(position[:, 0], position[:, 1], use, radius * (1.0 + 1e-9) + _TOLERANCE))
    found = np.empty((max(m, 1) * 4, 2), dtype=np.int64)
    dist = np.empty(max(m, 1) * 4)
    p = 0
    for r in range(m):
        i = idx[r]
        ix, iy = cell_of(grid, position[i, 0], position[i, 1])
        for cx in range(max(ix - 1, 0), min(ix + 2, grid.nx)):
            for cy in range(max(iy - 1, 0), min(iy + 2, grid.ny)):
                c = cx * grid.ny + cy
                for t in range(grid.start[c], grid.start[c + 1]):
                    j = grid.order[t]
                    if j <= i:
                        continue
                    d = centre_distance(position, i, j)
                    if not d < radius:
                        continue
                    if p == found.shape[0]:
                        found = np.concatenate((found, np.empty_like(found)))
                        dist = np.concatenate((dist, np.empty_like(dist)))
                    found[p, 0], found[p, 1], dist[p] = r, row[j], d
                    p += 1
    found, dist = found[:p], dist[:p]
    key = found[:, 0] * m + found[:, 1]
    sort = np.argsort(key)
    return found[sort], dist[sort]
