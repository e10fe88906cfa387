"""The centralised critic (MAPPO): what it sees, that the actor never reads it, and the route from
training to evaluation."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("stable_baselines3", reason="the rl extra is part of the dev install")

import torch  # noqa: E402
from gymnasium import spaces  # noqa: E402

import apf_marl  # noqa: E402
from apf_marl import policies  # noqa: E402
from apf_marl.rollout import run_episode  # noqa: E402
from apf_marl.training import TrainConfig, TrainConfigError, VectorSwarmVecEnv, train  # noqa: E402
from apf_marl.training.centralised import CentralisedCriticPolicy, CriticView  # noqa: E402

from conftest import scenario  # noqa: E402


def _world(position, velocity, heading, goal):
    return SimpleNamespace(position=np.array(position, float), velocity=np.array(velocity, float),
                           heading=np.array(heading, float), goal=np.array(goal, float))


def test_the_critic_sees_every_other_uav_nearest_first_in_its_heading_frame_and_not_the_ones_that_ended():
    world = _world(position=[[0, 0, 100], [200, 0, 100], [0, 40, 120]],
                   velocity=[[0, 20, 0], [-10, 0, 0], [0, 0, 0]],
                   heading=[np.pi / 2, np.pi, 0.0], goal=[[0, 400, 100], [200, 0, 100], [0, 40, 520]])
    view = CriticView(3, reach=400.0, v_max=20.0)
    block = view([world], np.array([[True, True, True]])).reshape(3, 2, 8)
    # UAV 0 flies north: UAV 2 (40 m north, 20 m up, 400 m under its goal) is nearest and dead
    # ahead, closing at 20 m/s; UAV 1 (at its goal) is 200 m to its right, flying west
    t = np.tanh(1.0)
    np.testing.assert_allclose(block[0, 0], [0.1, 0.0, 0.05, -1.0, 0.0, 0.0, t, 1.0], atol=1e-6)
    np.testing.assert_allclose(block[0, 1], [0.0, -0.5, 0.0, -1.0, 0.5, 0.0, 0.0, 1.0], atol=1e-6)
    # UAV 2 flies east and sees UAV 0 first (45 m against 205 m), 40 m to its right, 400 m from its goal
    np.testing.assert_allclose(block[2, 0, [0, 1, 2, 6]], [0.0, -0.1, -0.05, t], atol=1e-6)
    # UAV 1 has ended: every UAV sees it last, as zeros
    ended = view([world], np.array([[True, False, True]])).reshape(3, 2, 8)
    np.testing.assert_array_equal(ended[0, 1], 0.0)
    np.testing.assert_array_equal(ended[2, 1], 0.0)
    np.testing.assert_allclose(ended[0, 0], block[0, 0])


# three UAVs at full speed: uav_0 reaches its goal at step 45 while the others fly on (its env does
# not reset), the others are truncated at step 120 (their env resets)
STAGGERED = scenario(
    name="staggered", max_steps=120, bounds={"min": [-3000.0, -3000.0, 0.0], "max": [3000.0, 3000.0, 500.0]},
    agents=[{"start": [0.0, 0.0, 100.0], "goal": [100.0, 0.0, 100.0]},
            {"start": [0.0, 500.0, 100.0], "goal": [2500.0, 500.0, 100.0]},
            {"start": [0.0, -500.0, 100.0], "goal": [2500.0, -500.0, 100.0]}])


def test_the_centralised_critic_adds_its_block_after_the_actors_inputs_and_leaves_them_as_they_were():
    local = VectorSwarmVecEnv(STAGGERED, num_envs=2, seed=4)
    central = VectorSwarmVecEnv(STAGGERED, num_envs=2, seed=4, centralised_critic=True)
    assert central.actor_size == local.observation_space.shape[0]
    assert central.observation_space.shape == (local.actor_size + 2 * 8,)
    a, b = local.reset(), central.reset()
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(130):
        actions = np.clip([1.0, 0.0, 0.0] + rng.normal(0.0, 0.05, (local.num_envs, 3)), -1, 1).astype(np.float32)
        local.step_async(actions)
        central.step_async(actions)
        (a, ra, da, ia), (b, rb, db, ib) = local.step_wait(), central.step_wait()
        np.testing.assert_array_equal(a, b[:, :local.actor_size])
        np.testing.assert_array_equal(ra, rb)
        np.testing.assert_array_equal(da, db)
        for slot_a, slot_b in zip(ia, ib):
            if "terminal_observation" in slot_a and not slot_a.get("padding"):
                ends += 1
                np.testing.assert_array_equal(slot_a["terminal_observation"],
                                              slot_b["terminal_observation"][:local.actor_size])
    assert ends == 6
    flying = np.abs(b[:, local.actor_size:]).sum(axis=1) > 0
    assert flying.any()


def test_the_actor_never_reads_the_critics_block_and_the_critic_does():
    space = spaces.Box(-5.0, 5.0, (10,), dtype=np.float32)
    policy = CentralisedCriticPolicy(space, spaces.Box(-1.0, 1.0, (3,), dtype=np.float32), lambda _: 1e-3,
                                     actor_inputs=6, net_arch=[16, 16])
    x = torch.as_tensor(np.random.default_rng(1).uniform(-1, 1, (5, 10)), dtype=torch.float32)
    y = x.clone()
    y[:, 6:] += 1.0
    with torch.no_grad():
        same = policy.get_distribution(x).distribution.mean, policy.get_distribution(y).distribution.mean
        values = policy.predict_values(x), policy.predict_values(y)
    torch.testing.assert_close(*same)
    assert not torch.allclose(*values)


def test_a_centralised_critic_run_trains_saves_and_flies_as_ppo(tmp_path):
    path = train(TrainConfig(scenario="crossing_3uav", critic="centralised", timesteps=384, n_envs=2, n_steps=64,
                             batch_size=128, n_epochs=1, bounds_features=True), tmp_path / "mappo", progress=False)
    env = apf_marl.parallel_env("crossing_3uav")
    controller = policies.make(f"ppo:{path}", env)
    assert controller.critic_padding == 2 * 8
    # the flown action is SB3's deterministic prediction with the critic's block zero, bit for bit
    observations = np.random.default_rng(1).uniform(-500, 500, (64, env.layout.size))
    padded = np.concatenate([controller.features(observations), np.zeros((64, 16), np.float32)], axis=1)
    np.testing.assert_array_equal(controller.act_batch(observations, ["uav_0"] * 64)[:, :3],
                                  controller.model.predict(padded, deterministic=True)[0])
    episode = run_episode(env, controller, seed=0, max_steps=50)
    assert np.isfinite(episode.positions[~np.isnan(episode.positions)]).all()


def test_a_centralised_critic_needs_plain_ppo():
    with pytest.raises(TrainConfigError, match="critic: .*centralised applies to algo ppo only"):
        TrainConfig.parse({"algo": "recurrent_ppo", "critic": "centralised"})
    with pytest.raises(TrainConfigError, match="critic"):
        TrainConfig.parse({"critic": "global"})
    with pytest.raises(ValueError, match="centralised_critic needs features=True"):
        VectorSwarmVecEnv(STAGGERED, num_envs=1, features=False, centralised_critic=True)
