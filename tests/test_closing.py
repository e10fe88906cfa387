"""The charge for a predicted closest approach to another UAV (``closing_reward``): its geometry,
that it only adds to the env's reward, and its settings."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("stable_baselines3", reason="the rl extra is part of the dev install")

from apf_marl.training import TrainConfig, TrainConfigError, VectorSwarmVecEnv  # noqa: E402
from apf_marl.training.closing import ClosingCharge  # noqa: E402
from apf_marl.training.trainer import make_vec_env  # noqa: E402

from conftest import scenario  # noqa: E402


def _world(position, velocity):
    return SimpleNamespace(position=np.array(position, float), velocity=np.array(velocity, float))


def test_the_predicted_miss_is_the_closest_point_of_approach_within_the_horizon():
    charge = ClosingCharge(-2.0, horizon=5.0, distance=20.0)
    world = _world(position=[[0, 0, 100], [100, 0, 100],      # head on at 40 m/s: they meet in 2.5 s
                             [0, 500, 100], [0, 530, 100],    # side by side at the same velocity: 30 m
                             [1000, 0, 100], [1000, 300, 100]],  # closing at 20 m/s, 300 m apart: 15 s away
                   velocity=[[20, 0, 0], [-20, 0, 0], [20, 0, 0], [20, 0, 0], [0, 0, 0], [0, -20, 0]])
    flying = np.ones((1, 6), dtype=bool)
    miss = charge.predicted_miss([world], flying)[0]
    np.testing.assert_allclose(miss, [0.0, 0.0, 30.0, 30.0, 200.0, 200.0], atol=1e-9)
    np.testing.assert_allclose(charge([world], flying)[0], [-2.0, -2.0, 0.0, 0.0, 0.0, 0.0], atol=1e-12)


def test_a_pair_that_passes_wide_or_draws_apart_is_charged_by_how_close_it_comes():
    charge = ClosingCharge(-2.0, horizon=5.0, distance=20.0)
    # crossing: UAV 1 flies north along x = 10 and passes 10 m in front of UAV 0, which hovers;
    # UAV 2 flies away from UAV 3, 15 m apart now, so its closest approach is now
    world = _world(position=[[0, 0, 100], [10, -50, 100], [500, 0, 100], [515, 0, 100]],
                   velocity=[[0, 0, 0], [0, 20, 0], [-5, 0, 0], [5, 0, 0]])
    flying = np.ones((1, 4), dtype=bool)
    np.testing.assert_allclose(charge.predicted_miss([world], flying)[0], [10.0, 10.0, 15.0, 15.0], atol=1e-9)
    np.testing.assert_allclose(charge([world], flying)[0], [-1.0, -1.0, -0.5, -0.5], atol=1e-12)


def test_uavs_that_no_longer_fly_are_neither_charged_nor_counted():
    charge = ClosingCharge(-1.0, horizon=5.0, distance=20.0)
    world = _world(position=[[0, 0, 100], [50, 0, 100], [0, 300, 100]],
                   velocity=[[20, 0, 0], [-20, 0, 0], [0, 0, 0]])
    out = charge([world, world], np.array([[True, True, True], [True, False, True]]))
    np.testing.assert_allclose(out, [[-1.0, -1.0, 0.0], [0.0, 0.0, 0.0]], atol=1e-12)
    assert np.isinf(charge.predicted_miss([world], np.array([[True, False, False]]))[0, 0])


# two UAVs head on along y = 0 (they would meet at x = 0 after 7.5 s at full speed), a third far away
HEAD_ON = scenario(
    name="head_on", max_steps=60, bounds={"min": [-3000.0, -3000.0, 0.0], "max": [3000.0, 3000.0, 500.0]},
    agents=[{"start": [-150.0, 0.0, 100.0], "goal": [2500.0, 0.0, 100.0]},
            {"start": [150.0, 0.0, 100.0], "goal": [-2500.0, 0.0, 100.0]},
            {"start": [0.0, 2000.0, 100.0], "goal": [0.0, -2500.0, 100.0]}])


def test_the_env_adds_the_charge_to_its_own_reward_and_changes_nothing_else():
    plain = VectorSwarmVecEnv(HEAD_ON, num_envs=2, seed=3)
    charged = VectorSwarmVecEnv(HEAD_ON, num_envs=2, seed=3, closing_weight=-2.0, closing_horizon=5.0,
                                closing_distance=20.0)
    a, b = plain.reset(), charged.reset()
    np.testing.assert_array_equal(a, b)
    actions = np.tile(np.float32([1.0, 0.0, 0.0]), (plain.num_envs, 1))
    charges = []
    for _ in range(40):
        plain.step_async(actions)
        charged.step_async(actions)
        (a, ra, da, _), (b, rb, db, _) = plain.step_wait(), charged.step_wait()
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(da, db)
        expected = charged.closing([e.world for e in charged.vec.envs], charged._alive).reshape(-1)
        np.testing.assert_allclose(rb - ra, expected, atol=1e-4)
        charges.append(expected)
    charges = np.array(charges)
    # 300 m apart closing at 40 m/s (4 m a step: 300 − 4(k + 1) after step k). Beyond the 5 s
    # horizon (200 m) the predicted miss is the gap left at 5 s: no charge until it is under 20 m
    # (step 20), then 0.4 more a step while they close to 200 m (step 24), then the whole weight;
    # the same in both envs; the third UAV never pays
    head_on = charges[:, [0, 1, 3, 4]]
    assert (head_on[:20] == 0.0).all()
    np.testing.assert_allclose(head_on[24:], -2.0, atol=1e-6)
    np.testing.assert_allclose(np.diff(head_on[19:25], axis=0), -0.4, atol=1e-6)
    assert (charges[:, [2, 5]] == 0.0).all()


def test_the_settings_reach_the_env_and_bad_ones_are_refused_by_name():
    config = TrainConfig(scenario="crossing_3uav", closing_reward=-1.5, closing_horizon=4.0, n_envs=1)
    env = make_vec_env(config)
    assert (env.closing.weight, env.closing.horizon, env.closing.distance) == (-1.5, 4.0, 10.0)
    assert make_vec_env(TrainConfig(scenario="crossing_3uav", n_envs=1)).closing is None
    with pytest.raises(TrainConfigError, match="closing_reward"):
        TrainConfig.parse({"closing_reward": 1.0})
    with pytest.raises(TrainConfigError, match="closing_horizon: .*closing_reward below 0"):
        TrainConfig.parse({"closing_horizon": 3.0})
    with pytest.raises(TrainConfigError, match="closing_distance: .*closing_reward below 0"):
        TrainConfig.parse({"closing_distance": 25.0})
    with pytest.raises(ValueError, match="closing horizon must be > 0"):
        ClosingCharge(-1.0, horizon=0.0, distance=10.0)
