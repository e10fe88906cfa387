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


def test_twelve_uavs_through_25_cylinders_keep_l_safe_at_1_s_delay_and_half_the_packets_lost():
    """The degraded-link case of the reliability issue: 12 UAVs crossing through 25 cylinders,
    1.0 s latency, 50 % loss.  The development field whose closest pass was the smallest (13.8 m
    of 20, `apf-marl eval ... --split development`) and the next one: no UAV–UAV collision, and
    L_safe kept between UAVs."""
    from apf_marl import metrics
    from apf_marl.evaluation import episode_seed

    env = apf_marl.parallel_env("monte_carlo_5km_swarm", generator={"type": "monte_carlo_5km_swarm_v1", "n_uavs": 12,
                                                                     "n_cylinders": [25, 25]},
                                link={"delay": 1.0, "drop": 0.5, "max_age": 5.0})
    for k in (5, 8):
        m = metrics.episode_metrics(run_episode(env, controllers.make("negotiated_apf", env),
                                                seed=episode_seed(0, k)))
        assert m.collisions_uav == 0 and m.min_separation >= env.scenario.uav.safe_distance, k
