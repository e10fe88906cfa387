"""The charge for each step's propulsion energy (``energy_reward``): it bills what the ``energy``
metric counts, only adds to the env's reward, and its weight has the meaning its docs give."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("stable_baselines3", reason="the rl extra is part of the dev install")

from apf_marl import metrics  # noqa: E402
from apf_marl.training import TrainConfig, TrainConfigError, VectorSwarmVecEnv  # noqa: E402
from apf_marl.training.energy import EnergyCharge, range_speed, range_weight  # noqa: E402
from apf_marl.training.trainer import make_vec_env  # noqa: E402


def test_the_charges_of_a_flight_add_up_to_its_energy_metric():
    rng = np.random.default_rng(4)
    velocities = np.cumsum(rng.normal(0.0, 0.4, (200, 3)), axis=0) + [12.0, 0.0, 0.0]
    charge = EnergyCharge(-2.0, dt=0.1)
    steps = charge(velocities[None, :-1], velocities[None, 1:], np.ones((1, 199), bool))
    assert steps.sum() == pytest.approx(-2.0 * metrics.energy(velocities, 0.1) / 1000.0, rel=1e-12)
    # speeding up costs more than holding the speed; a UAV not charged pays nothing
    level, faster = np.array([[[15.0, 0.0, 0.0]]]), np.array([[[16.0, 0.0, 0.0]]])
    assert charge(level, faster, np.ones((1, 1), bool)) < charge(level, level, np.ones((1, 1), bool)) < 0.0
    assert charge(level, faster, np.zeros((1, 1), bool)) == 0.0


def test_the_range_weight_makes_the_best_one_step_speed_the_speed_of_least_energy_per_metre():
    v_star, e_star = range_speed(20.0)
    assert 18.0 < v_star < 18.6  # the rotary model's maximum-range speed (Zeng et al. 2019's UAV)
    weight = range_weight(1.0, 20.0, 0.1)
    speeds = np.arange(100, 2001) / 100.0
    v = np.zeros((1, speeds.size, 3))
    v[0, :, 0] = speeds
    step_reward = speeds / 20.0 + EnergyCharge(weight, 0.1)(v, v, np.ones((1, speeds.size), bool))[0]
    assert abs(speeds[np.argmax(step_reward)] - v_star) <= 0.05
    assert step_reward.max() == pytest.approx(0.0, abs=1e-3)  # at v* a metre pays what it costs


def test_the_env_adds_the_charge_to_its_own_reward_and_changes_nothing_else():
    plain = VectorSwarmVecEnv("crossing_3uav", num_envs=2, seed=3)
    charged = VectorSwarmVecEnv("crossing_3uav", num_envs=2, seed=3, energy_weight=-5.0)
    a, b = plain.reset(), charged.reset()
    np.testing.assert_array_equal(a, b)
    rng = np.random.default_rng(0)
    for _ in range(30):
        actions = rng.uniform(-1, 1, (plain.num_envs, 3)).astype(np.float32)
        before = charged.energy.velocities([e.world for e in charged.vec.envs])
        flying = charged._alive.copy()
        plain.step_async(actions)
        charged.step_async(actions)
        (a, ra, da, _), (b, rb, db, _) = plain.step_wait(), charged.step_wait()
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(da, db)
        after = charged.energy.velocities([e.world for e in charged.vec.envs])
        power = metrics.propulsion_power(before, after, 0.1)
        expected = np.where(flying & charged._alive, -5.0 * power * 0.1 / 1000.0, 0.0).reshape(-1)
        np.testing.assert_allclose(rb - ra, expected, atol=1e-5)
        assert (rb - ra)[flying.reshape(-1)].max() < 0.0


def test_the_setting_reaches_the_env_and_bad_ones_are_refused_by_name():
    assert make_vec_env(TrainConfig(scenario="crossing_3uav", energy_reward=-3.0, n_envs=1)).energy.weight == -3.0
    assert make_vec_env(TrainConfig(scenario="crossing_3uav", n_envs=1)).energy is None
    with pytest.raises(TrainConfigError, match="energy_reward"):
        TrainConfig.parse({"energy_reward": 1.0})
    with pytest.raises(ValueError, match="energy weight must be a number ≤ 0"):
        EnergyCharge(True, dt=0.1)
    with pytest.raises(ValueError, match="allowed: rotary, fixed_wing"):
        EnergyCharge(-1.0, dt=0.1, kind="balloon")
