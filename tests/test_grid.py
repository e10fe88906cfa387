"""The grid walks of large swarms (apf_marl/world/grid.py) against the all-pairs loops they
replace: the same bits on random swarms, clustered and spread, inside and outside the grid."""

from __future__ import annotations

import numpy as np
import pytest

from apf_marl.world import compiled, grid

_NONE = np.iinfo(np.int64).min // 2
NO_LIVE = np.zeros(0, dtype=np.int64)  # a link with per-pair state


def _swarm(rng: np.random.Generator, n: int, clustered: bool) -> np.ndarray:
    if clustered:  # a few tight clusters and duplicates: many equal distances
        centres = rng.uniform(0, 5000, (4, 3))
        p = centres[rng.integers(0, 4, n)] + rng.normal(0, 15, (n, 3))
        p[: n // 10] = p[n // 10: 2 * (n // 10)]
        return p
    return np.column_stack([rng.uniform(0, 5000, (n, 2)), rng.uniform(0, 300, n)])


@pytest.mark.parametrize("clustered", [False, True])
def test_nearest_distance_is_the_all_pairs_minimum(clustered):
    rng = np.random.default_rng(1 + clustered)
    for _ in range(5):
        n = int(rng.integers(150, 400))
        p = _swarm(rng, n, clustered)
        use = rng.random(n) < 0.6
        rel = p[:, None, :] - p[None, :, :]
        lower = np.triu(np.ones((n, n), dtype=bool), 1)
        rel = np.where(lower[..., None], rel, -rel.transpose(1, 0, 2))  # lower index first, as the kernels
        d = np.sqrt((rel * rel).sum(axis=-1))
        np.fill_diagonal(d, np.inf)
        expected = np.where(use[None, :], d, np.inf).min(axis=1)
        assert np.array_equal(grid.nearest_distance(p, use), expected)
        idx = np.flatnonzero(use)
        assert np.array_equal(compiled.separation(p, idx), expected)


@pytest.mark.parametrize("clustered", [False, True])
def test_close_pairs_are_the_all_pairs_ones_in_order(clustered):
    rng = np.random.default_rng(3 + clustered)
    for radius in (5.0, 40.0, 400.0):
        n = int(rng.integers(150, 300))
        p = _swarm(rng, n, clustered)
        idx = np.flatnonzero(rng.random(n) < 0.8)
        got, got_d = grid.close_pairs(p, idx, radius)
        want, want_d = compiled._all_close_pairs(p, idx, radius)
        assert np.array_equal(got, want) and np.array_equal(got_d, want_d)
    assert want.shape[0] > 100  # the largest radius found many pairs


@pytest.mark.parametrize(("drop", "old"), [(0.0, 0), (0.3, 12), (0.9, 40)])
def test_neighbor_block_grid_walk_is_the_all_pairs_block(drop, old):
    """Senders heard late, lost, never or long ago (up to ``old`` steps), receivers outside the
    senders' extent and ended ones that hear nobody; k below and above the senders heard."""
    rng = np.random.default_rng(int(drop * 10) + old)
    history, max_age, now = 52, 50, 60
    latest = now - 1
    for _ in range(6):
        n = int(rng.integers(130, 300))
        ring = rng.normal(0, 1, (history, n, 10))
        track = _swarm(rng, n, bool(rng.integers(0, 2)))
        drift = rng.normal(0, 3, (history, n, 3)).cumsum(axis=0)
        ring[:, :, 0:3] = track[None] + drift
        last = latest - rng.integers(0, old + 1, (n, n))
        last[rng.random((n, n)) < drop] = _NONE
        np.fill_diagonal(last, _NONE)
        last[: n // 20] = _NONE  # receivers that hear nobody
        position = track + rng.normal(0, 50, (n, 3))
        position[-5:] += 20000.0  # receivers far outside the grid
        for k in (1, 4, n + 3):
            dense = compiled.neighbor_block_dense(ring, last, NO_LIVE, latest, history, now, max_age, 0.1, position, k)
            walk = compiled.neighbor_block_grid(ring, last, NO_LIVE, latest, history, now, max_age, 0.1, position, k)
            assert np.array_equal(dense, walk)
    assert dense[..., -1].any()


def test_a_neighbor_block_with_nothing_valid_is_empty():
    rng = np.random.default_rng(0)
    n = 200
    ring = rng.normal(0, 1, (5, n, 10))
    last = np.full((n, n), _NONE, dtype=np.int64)
    block = compiled.neighbor_block_grid(ring, last, NO_LIVE, _NONE, 5, 10, 3, 0.1, rng.normal(0, 1, (n, 3)), 4)
    assert not block.any()
