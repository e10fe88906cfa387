"""Data link: latency, packet loss, range and message delivery (seed 000 §2.1)."""

from __future__ import annotations

import numpy as np
import pytest

import apf_marl
from apf_marl.world.link import DataLink
from conftest import constant_action, scenario

PAIR = [
    {"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0]},
    {"start": [0.0, 100.0, 100.0], "goal": [900.0, 300.0, 100.0]},
]


def run_pair(steps=40, **link):
    env = apf_marl.parallel_env(scenario(agents=PAIR, link=link))
    obs, _ = env.reset(seed=3)
    history = [(env.world.time, env.world.position.copy(), obs)]
    for k in range(steps):
        obs, *_ = env.step({a: constant_action(env, a, v=0.3, w=0.2 * (i + 1), m=0.1) for i, a in enumerate(env.agents)})
        history.append((env.world.time, env.world.position.copy(), obs))
    return env, history


@pytest.mark.parametrize("delay", [0.0, 0.1, 0.3, 0.25, 0.17])
def test_broadcast_arrives_after_exactly_the_latency(delay):
    env, history = run_pair(delay=delay)
    dt = env.scenario.dt
    for k, (t, _, obs) in enumerate(history):
        f = env.decode(obs["uav_1"])
        sent_step = int(np.floor((t - delay) / dt + 1e-9))
        if sent_step < 0:
            assert not f["neighbors"]["valid"][0]
            continue
        assert f["neighbors"]["valid"][0]
        assert f["neighbors"]["age"][0] == pytest.approx(t - sent_step * dt, abs=1e-5)
        assert f["neighbors"]["age"][0] >= delay - 1e-6
        sender_then = history[sent_step][1][0]
        receiver_now = history[k][1][1]
        np.testing.assert_allclose(f["neighbors"]["rel_position"][0], sender_then - receiver_now, atol=1e-3)


def test_no_loss_means_every_packet_arrives():
    env, history = run_pair(steps=100, delay=0.1, drop=0.0)
    assert env.world.link.lost == 0 and env.world.link.sent > 0
    for _, _, obs in history[2:]:
        for a in ("uav_0", "uav_1"):
            assert env.decode(obs[a])["neighbors"]["age"][0] == pytest.approx(0.1, abs=1e-6)


@pytest.mark.parametrize("p", [0.1, 0.3, 0.7])
def test_loss_rate_matches_probability(p):
    agents = [{"start": [100.0 * i, 0.0, 100.0], "goal": [100.0 * i, 900.0, 100.0]} for i in range(10)]
    env = apf_marl.parallel_env(scenario(agents=agents, link={"drop": p}))
    env.reset(seed=11)
    for _ in range(150):
        env.step({a: constant_action(env, a, v=-0.5) for a in env.agents})
    link = env.world.link
    assert link.sent >= 10_000
    assert abs(link.lost / link.sent - p) < 0.02


def test_lost_packets_make_information_older():
    env, history = run_pair(steps=200, delay=0.1, drop=0.5)
    ages = [env.decode(o["uav_1"])["neighbors"]["age"][0] for _, _, o in history[5:]]
    assert max(ages) > 0.1 + 1e-6 and min(ages) == pytest.approx(0.1, abs=1e-6)


def test_out_of_range_hears_nothing():
    env, history = run_pair(delay=0.0, range=50.0)  # the pair is 100 m apart and diverging
    assert all(not env.decode(o[a])["neighbors"]["valid"][0] for _, _, o in history for a in o)
    env, history = run_pair(delay=0.0, range=150.0)
    assert all(env.decode(o["uav_1"])["neighbors"]["valid"][0] for _, _, o in history[:10])


def test_message_travels_with_the_next_packet():
    env = apf_marl.parallel_env(scenario(agents=PAIR, link={"delay": 0.2, "message_size": 2}))
    env.reset(seed=0)
    got = []
    for k in range(8):
        msg = [0.5, -0.25] if k == 0 else [0.0, 0.0]
        obs, *_ = env.step({a: np.array([0.0, 0.0, 0.0, *msg], dtype=np.float32) for a in env.agents})
        got.append(env.decode(obs["uav_1"])["neighbors"]["message"][0].tolist())
    # chosen at t = 0, broadcast with the state of t = 0.1, received at t = 0.3 (after step 3)
    assert got[2] == [0.5, -0.25]
    assert got[1] == [0.0, 0.0] and got[3] == [0.0, 0.0]


def test_stale_entries_expire_after_max_age():
    # The pair starts 100 m apart and diverges; beyond 110 m no packet is received any more.
    env, history = run_pair(steps=150, delay=0.0, range=110.0, max_age=1.0)
    nb = [env.decode(o["uav_1"])["neighbors"] for _, _, o in history]
    valid = [bool(n["valid"][0]) for n in nb]
    ages = [float(n["age"][0]) for n in nb]
    assert valid[0] and not valid[-1]
    assert max(a for a, v in zip(ages, valid) if v) == pytest.approx(1.0, abs=1e-5)
    last_fresh = max(k for k, a in enumerate(ages) if valid[k] and a == 0.0)
    assert valid[last_fresh + 10] and not valid[last_fresh + 11]


@pytest.mark.parametrize("n", [12, 150])  # 150: the neighbor kernel's grid walk
def test_a_uniform_link_is_the_per_pair_link(n):
    """A link without loss or range keeps no per-pair state (``uniform``); step for step it
    holds what the per-pair link holds — UAVs ending one by one, packets in flight — and when a
    sender comes back to life it turns into the per-pair form exactly."""
    rng = np.random.default_rng(n)
    uniform = DataLink(n, 10, 0.1, 0.3, 0.0, None, max_age=0.6)
    pairs = DataLink(n, 10, 0.1, 0.3, 0.0, None, max_age=0.6)
    pairs._to_pairs()
    assert uniform.uniform and not pairs.uniform and uniform.pair_step.size == 0
    position = rng.uniform(-500, 500, (n, 3))
    senders = np.ones(n, dtype=bool)
    for step in range(40):
        if step < 25:
            senders &= rng.random(n) > 0.05  # UAVs end and stay ended
        elif step == 25:
            senders[np.flatnonzero(~senders)[:2]] = True  # two come back: the per-pair form from now
        position = position + rng.uniform(-3, 3, (n, 3))
        payload = np.concatenate([position, rng.uniform(-5, 5, (n, 7))], axis=1)
        for link in (uniform, pairs):
            link.broadcast_state(step, payload[:, :3], payload[:, 3:6], payload[:, 6:], senders.copy(), rng)
            link.deliver(step)
        assert uniform.uniform == (step < 25)
        assert np.array_equal(uniform.last_step, pairs.last_step)
        assert (uniform.sent, uniform.latest) == (pairs.sent, pairs.latest)
        assert np.array_equal(uniform.neighbor_block(step, position, 4), pairs.neighbor_block(step, position, 4))
    assert (~senders).sum() > 2  # ended senders, heard by nobody
