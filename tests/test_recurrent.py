"""RecurrentPPO (``algo: recurrent_ppo``): the whole-sequence LSTM pass, the config, and the
per-UAV LSTM state of a recurrent policy flown as a controller."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

pytest.importorskip("sb3_contrib", reason="the rl extra is part of the dev install")

import torch as th  # noqa: E402
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy  # noqa: E402

import apf_marl  # noqa: E402
from apf_marl import evaluation, policies  # noqa: E402
from apf_marl.training import TrainConfig, TrainConfigError, train  # noqa: E402
from apf_marl.training.recurrent import SequenceLstmPolicy  # noqa: E402

from conftest import scenario  # noqa: E402

CROSSING = scenario(
    name="lstm_crossing", max_steps=80,
    agents=[{"start": [-100.0, 0.0, 100.0], "goal": [100.0, 0.0, 100.0]},
            {"start": [0.0, -100.0, 100.0], "goal": [0.0, 100.0, 100.0]}],
    link={"delay": 0.1, "drop": 0.1})


def _sequences(starts: list[list[int]]) -> tuple[th.Tensor, tuple[th.Tensor, th.Tensor], th.Tensor, th.nn.LSTM]:
    """Random features for len(starts) padded sequences, with those episode starts, and an LSTM."""
    th.manual_seed(0)
    n_seq, length = len(starts), len(starts[0])
    lstm = th.nn.LSTM(5, 8)
    features = th.randn(n_seq * length, 5)
    states = (th.randn(1, n_seq, 8), th.randn(1, n_seq, 8))
    return features, states, th.tensor(starts, dtype=th.float32).flatten(), lstm


@pytest.mark.parametrize("starts", [
    [[1, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0]],  # as the rollout buffer cuts them
    [[0, 0, 1, 0, 0, 0], [1, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 0]],  # a start inside: step by step
])
def test_the_whole_sequence_lstm_pass_equals_sb3_contribs_step_by_step_pass(starts):
    features, states, episode_starts, lstm = _sequences(starts)
    with th.no_grad():
        ours, ours_states = SequenceLstmPolicy._process_sequence(features, states, episode_starts, lstm)
        theirs, their_states = RecurrentActorCriticPolicy._process_sequence(features, states, episode_starts, lstm)
    assert ours.shape == theirs.shape == (features.shape[0], 8)
    np.testing.assert_allclose(ours.numpy(), theirs.numpy(), atol=1e-6)
    for a, b in zip(ours_states, their_states):
        np.testing.assert_allclose(a.numpy(), b.numpy(), atol=1e-6)
    # a start zeroes the state: the first output of sequence 0 does not depend on its initial state
    if starts[0][0]:
        again, _ = SequenceLstmPolicy._process_sequence(features, (states[0] * 5, states[1] * 5), episode_starts, lstm)
        np.testing.assert_allclose(again[0].detach().numpy(), ours[0].numpy(), atol=1e-6)


def test_lstm_width_is_a_recurrent_setting_only():
    assert TrainConfig(algo="recurrent_ppo").lstm_size == 128
    assert TrainConfig(algo="recurrent_ppo", lstm_hidden_size=32).lstm_size == 32
    with pytest.raises(TrainConfigError, match="lstm_hidden_size: Value error, applies to algo recurrent_ppo "
                                               "only, not 'ppo'"):
        TrainConfig.parse({"algo": "ppo", "lstm_hidden_size": 32})
    with pytest.raises(TrainConfigError, match="algo: Input should be 'ppo' or 'recurrent_ppo'"):
        TrainConfig.parse({"algo": "a2c"})


@pytest.fixture(scope="module")
def recurrent_model(tmp_path_factory) -> tuple[str, str]:
    folder = tmp_path_factory.mktemp("lstm")
    spec = folder / "lstm_crossing.yaml"
    spec.write_text(yaml.safe_dump(CROSSING))
    model = train(TrainConfig(algo="recurrent_ppo", scenario=str(spec), timesteps=512, n_envs=2, n_steps=128,
                              batch_size=128, n_epochs=1, net_arch=[16], lstm_hidden_size=16),
                  folder / "run", progress=False)
    return str(model), str(spec)


def _actions(policy, env, agents: list[str], steps: int) -> np.ndarray:
    observations, _ = env.reset(seed=3)
    policy.reset(seed=3)
    out = []
    for _ in range(steps):
        actions = policy.act({a: observations[a] for a in agents})
        out.append(np.stack([actions[a] for a in agents]))
        observations, *_ = env.step({a: actions.get(a, np.zeros(7, dtype=np.float32)) for a in env.agents})
    return np.stack(out)


def test_a_recurrent_policy_carries_each_uavs_own_lstm_state(recurrent_model):
    model, spec = recurrent_model
    env = apf_marl.parallel_env(spec)
    policy = policies.make(f"ppo:{model}", env)
    both = _actions(policy, env, ["uav_0", "uav_1"], 4)
    again = _actions(policy, env, ["uav_0", "uav_1"], 4)
    np.testing.assert_array_equal(both, again)  # reset forgets every state
    # uav_0's actions do not depend on which other UAVs share its batch
    alone = policies.make(f"ppo:{model}", env)
    env_alone = apf_marl.parallel_env(spec)
    observations, _ = env_alone.reset(seed=3)
    alone.reset(seed=3)
    mine = []
    for t in range(4):
        mine.append(alone.act({"uav_0": observations["uav_0"]})["uav_0"])
        observations, *_ = env_alone.step({"uav_0": mine[-1], "uav_1": both[t, 1]})
    np.testing.assert_allclose(np.stack(mine), both[:, 0], atol=1e-6)


def test_a_recurrent_policy_remembers(recurrent_model):
    """Fed the same observation twice, an LSTM policy answers from a different state the second time."""
    model, spec = recurrent_model
    env = apf_marl.parallel_env(spec)
    policy = policies.make(f"ppo:{model}", env)
    observations, _ = env.reset(seed=0)
    policy.reset(seed=0)
    x = {"uav_0": observations["uav_0"]}
    first = policy.act(x)["uav_0"]
    second = policy.act(x)["uav_0"]
    assert not np.allclose(first, second, atol=1e-7)
    policy.reset(seed=0)
    np.testing.assert_array_equal(policy.act(x)["uav_0"], first)


def test_a_recurrent_policy_is_scored_by_the_harness(recurrent_model):
    model, spec = recurrent_model
    rows = evaluation.evaluate([f"ppo:{model}"], spec, episodes=2, seed=0, workers=2)
    assert [r["controller"] for r in rows] == [f"ppo:{model}"] * 2
    assert all(r["steps"] > 0 for r in rows)

    def outcome(r: dict) -> dict:
        return {k: "nan" if isinstance(v, float) and np.isnan(v) else v
                for k, v in r.items() if k not in ("act_time", "wall_time")}

    serial = evaluation.evaluate([f"ppo:{model}"], spec, episodes=2, seed=0, workers=1)
    assert [outcome(r) for r in rows] == [outcome(r) for r in serial]  # the state does not leak across workers
