"""RLlib's own code on the env (run by ``make test-rllib`` in its own venv; skipped elsewhere)."""

from __future__ import annotations

import pytest

pytest.importorskip("ray.rllib")

import apf_marl  # noqa: E402
from apf_marl import controllers  # noqa: E402


def test_rllib_wrapper_runs_an_episode_to_its_end_with_the_negotiated_apf():
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    env = ParallelPettingZooEnv(apf_marl.parallel_env("ring_swap_6uav", max_steps=416))
    obs, _ = env.reset(seed=1)
    ctrl = controllers.make("negotiated_apf", env.par_env)
    for _ in range(417):
        obs, _, term, trunc, _ = env.step(ctrl.act(obs))
        if term["__all__"] or trunc["__all__"]:
            break
    assert term["__all__"] or trunc["__all__"]


def test_rllib_mixed_end_closes_the_episode():
    """One UAV reaches its goal on the step the time limit truncates the other."""
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    spec = {"name": "mixed", "dt": 0.1, "max_steps": 1, "bounds": {"min": [-1000.0, -1000.0, 0.0],
                                                                  "max": [1000.0, 1000.0, 300.0]},
            "agents": [{"start": [0.0, 0.0, 100.0], "goal": [11.0, 0.0, 100.0]},
                       {"start": [0.0, 300.0, 100.0], "goal": [900.0, 300.0, 100.0]}]}
    env = ParallelPettingZooEnv(apf_marl.parallel_env(spec))
    env.reset(seed=0)
    _, _, term, trunc, _ = env.step({a: env.par_env.action_space(a).high for a in env.par_env.agents})
    assert term["uav_0"] and trunc["__all__"]


def test_rllib_ppo_trains_one_iteration():
    from ray.rllib.algorithms.ppo import PPOConfig

    from apf_marl.integrations.rllib import register

    name = register("apf_ring_test", "ring_swap_6uav", max_steps=200)
    config = (PPOConfig().environment(name).framework("torch")
              .env_runners(num_env_runners=0, rollout_fragment_length=200)
              .training(train_batch_size_per_learner=400, minibatch_size=200, num_epochs=1)
              .multi_agent(policies={"shared"}, policy_mapping_fn=lambda agent_id, *args, **kwargs: "shared"))
    algo = config.build_algo()
    try:
        result = algo.train()
    finally:
        algo.stop()
    assert result["env_runners"]["num_env_steps_sampled"] >= 400
