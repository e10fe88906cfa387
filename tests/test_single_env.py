"""The single-UAV Gymnasium env: Gymnasium's checker via gym.make, and agreement with the ParallelEnv."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.utils.env_match import check_environments_match

import apf_marl
from apf_marl.environment import SingleUavEnv


@pytest.mark.parametrize("scenario", ["u_trap", "monte_carlo_5km"])
def test_gymnasium_check_env_via_make(scenario):
    env = gym.make("apf_marl/SingleUav-v0", scenario=scenario, max_steps=200)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=True)
    check_environments_match(env, gym.make("apf_marl/SingleUav-v0", scenario=scenario, max_steps=200),
                             num_steps=300, seed=3, skip_rew=False, info_comparison="equivalence")


def test_single_env_equals_the_parallel_env():
    single = SingleUavEnv("u_trap", link={"drop": 0.2})
    par = apf_marl.parallel_env("u_trap", link={"drop": 0.2})
    o1, _ = single.reset(seed=4)
    o2, _ = par.reset(seed=4)
    np.testing.assert_array_equal(o1, o2["uav_0"])
    rng = np.random.default_rng(0)
    for _ in range(100):
        a = rng.uniform(-1, 1, single.action_space.shape).astype(np.float32)
        s = single.step(a)
        p = par.step({"uav_0": a})
        np.testing.assert_array_equal(s[0], p[0]["uav_0"])
        assert s[1:4] == (p[1]["uav_0"], p[2]["uav_0"], p[3]["uav_0"])
        if s[2] or s[3]:
            break


def test_single_env_refuses_multi_agent_scenarios():
    with pytest.raises(ValueError, match="exactly one agent, 'crossing_3uav' has 3"):
        SingleUavEnv("crossing_3uav")
