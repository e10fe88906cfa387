"""Negotiated APF under latency and packet loss: zero collisions in crossing and ring swap.

Every combination of latency 0, 0.25, 0.5 s and loss 0, 10, 30 %, over 20 seeds each (the
seed drives packet loss and the controller's priority tokens).  Episodes run in two worker
processes; each is deterministic, so the split does not change the result.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
from concurrent.futures import ProcessPoolExecutor

import pytest

import apf_marl
from apf_marl import controllers
from apf_marl.rollout import run_episode

DELAYS = (0.0, 0.25, 0.5)
DROPS = (0.0, 0.1, 0.3)
SEEDS = range(20)


def _episode(args: tuple[str, float, float, int]) -> tuple[tuple, int, bool, float]:
    scen, delay, drop, seed = args
    env = apf_marl.parallel_env(scen, link={"delay": delay, "drop": drop})
    ep = run_episode(env, controllers.make("negotiated_apf", env), seed=seed)
    return args, ep.collisions, ep.success, ep.min_separation


@pytest.mark.parametrize("scen", ["crossing_3uav", "ring_swap_6uav"])
def test_negotiated_apf_has_zero_collisions_under_latency_and_loss(scen):
    jobs = [(scen, d, p, s) for d, p in itertools.product(DELAYS, DROPS) for s in SEEDS]
    with ProcessPoolExecutor(max_workers=2, mp_context=mp.get_context("fork")) as pool:
        results = list(pool.map(_episode, jobs, chunksize=6))
    assert len(results) == 180
    collided = [(args, n) for args, n, _, _ in results if n]
    assert collided == []
    unfinished = [args for args, _, ok, _ in results if not ok]
    assert unfinished == []
