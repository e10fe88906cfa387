"""RL with Stable-Baselines3: the VecEnv adapter, residual RL, the train/eval split, training."""

from __future__ import annotations

import csv
import hashlib
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3", reason="the rl extra is part of the dev install")

from stable_baselines3.common.vec_env import VecCheckNan  # noqa: E402

import apf_marl  # noqa: E402
from apf_marl import controllers, evaluation, policies  # noqa: E402
from apf_marl import slots as S  # noqa: E402
from apf_marl.cli import main  # noqa: E402
from apf_marl.rollout import run_episode  # noqa: E402
from apf_marl.training import (  # noqa: E402
    PolicyFeatures,
    ResidualEnv,
    SwarmVecEnv,
    TrainConfig,
    TrainConfigError,
    is_train_seed,
    residual_command,
    train,
    train_seed,
)

from conftest import scenario  # noqa: E402

# three UAVs flying straight at full speed: uav_0 reaches its goal at step 45, uav_1 at step
# 145, uav_2 is still flying when the 200-step limit truncates the episode
STAGGERED = scenario(
    name="staggered",
    max_steps=200,
    bounds={"min": [-3000.0, -3000.0, 0.0], "max": [3000.0, 3000.0, 500.0]},
    agents=[
        {"start": [0.0, 0.0, 100.0], "goal": [100.0, 0.0, 100.0]},
        {"start": [0.0, 500.0, 100.0], "goal": [300.0, 500.0, 100.0]},
        {"start": [0.0, -500.0, 100.0], "goal": [2500.0, -500.0, 100.0]},
    ],
    link={"delay": 0.1, "drop": 0.2},
)


def full_speed(n: int) -> np.ndarray:
    return np.tile(np.array([1.0, 0.0, 0.0], dtype=np.float32), (n, 1))


def raw_ends(seed: int, steps: int) -> list[tuple[int, str, bool, bool]]:
    """(step, agent, terminated, truncated) of every agent end in the raw env."""
    env = apf_marl.parallel_env(STAGGERED)
    env.reset(seed=seed)
    out = []
    for t in range(1, steps + 1):
        _, _, term, trunc, _ = env.step({a: np.array([1, 0, 0, 0, 0, 0, 0], dtype=np.float32) for a in env.agents})
        out += [(t, a, term[a], trunc[a]) for a in term if term[a] or trunc[a]]
        if not env.agents:
            break
    return out


def test_vec_env_ends_at_the_raw_env_steps():
    venv = VecCheckNan(SwarmVecEnv([lambda: apf_marl.parallel_env(STAGGERED)] * 2, seed=3), raise_exception=True)
    inner = venv.venv
    names = inner.agent_names
    obs = venv.reset()
    assert obs.shape == (6, inner.features.size)
    ends: dict[int, list] = {0: [], 1: []}
    padding_dones: dict[int, list] = {0: [], 1: []}
    features = inner.features
    for t in range(1, 201):
        obs, rewards, dones, infos = venv.step(full_speed(6))
        for j in np.flatnonzero(dones):
            e, a = divmod(int(j), 3)
            info = infos[j]
            if info.get("padding"):
                padding_dones[e].append((t, names[a]))
                assert not info["TimeLimit.truncated"] and not info["terminal_observation"].any()
                continue
            truncated = info["TimeLimit.truncated"]
            ends[e].append((t, names[a], not truncated, truncated))
            assert info["terminal_observation"].shape == (features.size,)
            assert info["episode"]["l"] == t
        for j, info in enumerate(infos):
            if info.get("padding") and not dones[j]:
                assert rewards[j] == 0.0 and not obs[j].any()
    for e in (0, 1):
        seed = inner.reset_seeds_used[e][0]
        assert is_train_seed(seed)
        assert ends[e] == raw_ends(seed, 200)
        assert [t for t, *_ in ends[e]] == [45, 145, 200]
        assert [tr for *_, tr in ends[e]] == [False, False, True]
        # the padding segments of the two finished agents close when the env resets
        assert padding_dones[e] == [(200, "uav_0"), (200, "uav_1")]
        assert len(inner.reset_seeds_used[e]) == 2  # reset again after step 200


def test_vec_env_terminal_observation_and_rewards_match_the_raw_env():
    venv = SwarmVecEnv([lambda: apf_marl.parallel_env(STAGGERED)], seed=5)
    venv.reset()
    env = apf_marl.parallel_env(STAGGERED)
    raw_obs, _ = env.reset(seed=venv.reset_seeds_used[0][0])
    action = {a: np.array([1, 0, 0, 0, 0, 0, 0], dtype=np.float32) for a in env.agents}
    for t in range(1, 60):
        obs, rewards, dones, infos = venv.step(full_speed(3))
        raw_obs, raw_rew, term, trunc, _ = env.step({a: action[a] for a in env.agents})
        for a, r in raw_rew.items():
            j = venv.agent_names.index(a)
            assert rewards[j] == np.float32(r)
            expected = venv.features(raw_obs[a])
            got = infos[j]["terminal_observation"] if dones[j] else obs[j]
            np.testing.assert_array_equal(got, expected)


def test_vec_env_seed_makes_runs_reproducible_and_rejects_nan():
    def rollout(seed: int) -> np.ndarray:
        venv = SwarmVecEnv([lambda: apf_marl.parallel_env(STAGGERED)], seed=None)
        venv.seed(seed)
        first = venv.reset()
        for _ in range(30):
            obs, *_ = venv.step(full_speed(3))
        return np.concatenate([first, obs])

    np.testing.assert_array_equal(rollout(1), rollout(1))
    assert not np.array_equal(rollout(1), rollout(2))
    venv = SwarmVecEnv([lambda: apf_marl.parallel_env(STAGGERED)], seed=0)
    venv.reset()
    bad = full_speed(3)
    bad[1, 1] = np.nan
    with pytest.raises(ValueError, match="non-finite actions in slots \\[1\\]"):
        venv.step(bad)


def _field_key(env) -> str:
    parts = [np.array([a.start + a.goal for a in env.field_agents]).tobytes(),
             repr([o.model_dump() for o in env.field_obstacles]).encode()]
    return hashlib.sha256(b"".join(parts)).hexdigest()


def test_training_fields_are_disjoint_from_evaluation_fields():
    eval_seeds = {evaluation.episode_seed(s, k) for s in range(3) for k in range(300)}
    assert all(0 <= x < 2**32 and not is_train_seed(x) for x in eval_seeds)
    train_seeds = {train_seed(s, e, k) for s in range(3) for e in range(4) for k in range(100)}
    assert all(is_train_seed(x) for x in train_seeds) and not train_seeds & eval_seeds
    env = apf_marl.parallel_env("monte_carlo_5km")
    eval_fields = set()
    for k in range(60):
        env.reset(seed=evaluation.episode_seed(0, k))
        eval_fields.add(_field_key(env))
    venv = SwarmVecEnv([lambda: apf_marl.parallel_env("monte_carlo_5km")] * 3, seed=0)
    venv.reset()
    train_fields = {_field_key(e) for e in venv.envs}
    assert len(eval_fields) == 60 and len(train_fields) == 3 and not train_fields & eval_fields


def test_the_training_fields_of_the_learned_baselines_are_never_test_fields():
    """``train_fields_2km`` (configs/ppo_mc5km.yaml) as ``train`` steps it: the first resets and
    the automatic ones draw training seeds, and its fields are 2 km ones, unlike any of
    ``monte_carlo_5km``'s test fields."""
    from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

    venv = VectorSwarmVecEnv("train_fields_2km", 4, seed=3)
    venv.reset()
    seeds = [e._np_random_seed for e in venv.vec.envs]
    assert all(is_train_seed(x) for x in seeds)
    assert all(is_train_seed(venv.vec.autoreset_seed(b, k)) for b in range(4) for k in range(1, 50))
    for e in venv.vec.envs:
        assert np.all(e.world.goal[:, :2] < 2000.0) and e.world.obstacles.n <= 26
    env = apf_marl.parallel_env("monte_carlo_5km")
    env.reset(seed=evaluation.episode_seed(1000, 0))
    assert np.all(env.world.goal[:, :2] > 4000.0)  # a test field's goal lies 4.4-4.8 km out


def test_the_swarm_training_fields_share_the_test_generator_but_never_a_test_field():
    """``train_swarm_5km`` (configs/ppo_swarm_mc5km.yaml) draws from ``monte_carlo_5km_swarm``'s
    generator, so only the seed split keeps its fields apart: every reset seed ``train`` uses is a
    training seed, and none of the fields it builds is one of the swarm test fields."""
    from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

    venv = VectorSwarmVecEnv("train_swarm_5km", 3, seed=11, feature_switches={"bounds": True})
    venv.reset()
    assert all(is_train_seed(e._np_random_seed) for e in venv.vec.envs)
    assert all(is_train_seed(venv.vec.autoreset_seed(b, k)) for b in range(3) for k in range(1, 50))
    test = apf_marl.parallel_env("monte_carlo_5km_swarm")
    test_starts = []
    for k in range(100):
        test.reset(seed=evaluation.episode_seed(evaluation.SPLITS["test"], k))
        test_starts.append(test.world.position.copy())
    for e in venv.vec.envs:
        assert e.scenario.generator == test.scenario.generator  # the same generator ...
        assert not any(np.array_equal(e.world.position, p) for p in test_starts)  # ... never a test field
    assert venv.observation_space.shape == (venv.features.size,) and venv.features.bounds


def test_residual_command_bounds_and_message_slots():
    base = np.array([[0.9, -0.2, 0.0, 0.3, -0.4, 0.5, 1.0]], dtype=np.float32)
    out = residual_command(base, np.array([[1.0, 1.0, -3.0]]), alpha=0.5)
    np.testing.assert_allclose(out[0, :3], [1.0, 0.3, -0.5], rtol=0, atol=1e-7)
    np.testing.assert_array_equal(out[0, 3:], base[0, 3:])
    np.testing.assert_array_equal(residual_command(base, np.zeros((1, 3)), 0.5), base)
    with pytest.raises(ValueError, match="alpha"):
        ResidualEnv(apf_marl.parallel_env("crossing_3uav"), "negotiated_apf", alpha=0.0)


def test_residual_channels_leave_the_other_command_slots_to_the_base():
    """``residual_channels``: the slots left out fly the base command whatever the residual says;
    the named ones are corrected as before; bad names and non-residual runs are refused."""
    from apf_marl.training.residual import channel_mask

    rng = np.random.default_rng(0)
    base = rng.uniform(-0.5, 0.5, (5, 7)).astype(np.float32)
    r = rng.uniform(-1, 1, (5, 3)).astype(np.float32)
    full = residual_command(base, r, 0.2)
    some = residual_command(base, r, 0.2, mask=channel_mask(["speed", "turn"]))
    assert np.array_equal(some[:, 2], base[:, 2]) and np.array_equal(some[:, :2], full[:, :2])
    assert np.array_equal(some[:, 3:], base[:, 3:])
    assert channel_mask(None) is None
    with pytest.raises(ValueError, match="choose one or more of speed, turn, climb"):
        channel_mask(["yaw"])
    with pytest.raises(ValueError, match="(?s)residual_channels.*applies to residual RL only"):
        TrainConfig(residual_channels=["speed"])
    with pytest.raises(ValueError, match="(?s)residual_channels.*at most once"):
        TrainConfig(residual="negotiated_apf", residual_channels=["speed", "speed"])


def test_a_relative_speed_correction_scales_the_base_speed_and_never_stops_a_moving_uav():
    """``residual_speed: relative``: v′ = v·(1 + α·g·r) on a [0, v_max] speed range (b + 1 ∝ v), the
    other slots corrected as before; a base creeping at 1 m/s of 20 stays moving under the
    strongest braking, where an additive correction stops it; bad names are refused."""
    from apf_marl.training.residual import checked_speed

    base = np.array([[-0.9, 0.1, 0.0, 0.5], [1.0, -0.2, 0.3, 0.0]], dtype=np.float32)  # 1 m/s and 20 m/s
    r = np.array([[-1.0, 0.5, -0.5], [-0.5, 1.0, 1.0]], dtype=np.float32)
    rel = residual_command(base, r, 0.2, speed="relative")
    add = residual_command(base, r, 0.2)
    np.testing.assert_allclose((rel[:, 0] + 1) / 2 * 20.0, [0.8, 18.0], atol=1e-5)
    np.testing.assert_array_equal(rel[:, 1:], add[:, 1:])
    assert add[0, 0] == -1.0  # additive: stopped
    gated = residual_command(base, r, 0.2, gate=np.array([0.5, 0.0]), speed="relative")
    np.testing.assert_allclose((gated[:, 0] + 1) / 2 * 20.0, [0.9, 20.0], atol=1e-5)
    with pytest.raises(ValueError, match="allowed: additive, relative"):
        checked_speed("multiplicative")
    with pytest.raises(ValueError, match="(?s)residual_speed.*applies to residual RL only"):
        TrainConfig(residual_speed="relative")
    assert TrainConfig(residual="negotiated_apf", residual_speed="relative").residual_speed == "relative"


def test_the_residual_charge_costs_the_correction_the_policy_outputs_even_where_the_bounds_cut_it():
    """``residual_charge``: reward = the uncharged reward + charge·Σ|clip(r)| over the corrected
    slots, the same flights; a speed correction the base's full speed saturates still costs."""
    from apf_marl.training.residual import channel_mask, residual_cost

    r = np.array([[0.5, -0.25, 2.0], [0.0, 0.0, 0.0]], dtype=np.float32)
    np.testing.assert_allclose(residual_cost(r, -0.1), [-0.175, 0.0])
    np.testing.assert_allclose(residual_cost(r, -0.1, channel_mask(["speed", "turn"])), [-0.075, 0.0])
    plain, charged = (ResidualEnv(apf_marl.parallel_env("u_trap"), "negotiated_apf", alpha=0.2, charge=c)
                      for c in (0.0, -0.1))
    o1, _ = plain.reset(seed=4)
    o2, _ = charged.reset(seed=4)
    residual = np.array([1.0, 0.3, -0.2], dtype=np.float32)
    saturated = 0
    for _ in range(20):
        saturated += o1["uav_0"][-3] == 1.0  # the base command's speed slot: full speed
        o1, r1, *_ = plain.step({a: residual for a in plain.agents})
        o2, r2, *_ = charged.step({a: residual for a in charged.agents})
        np.testing.assert_array_equal(o1["uav_0"], o2["uav_0"])
        assert r2["uav_0"] == pytest.approx(r1["uav_0"] - 0.15, abs=1e-6)
    assert saturated > 0
    with pytest.raises(ValueError, match="charge must be a number <= 0"):
        ResidualEnv(apf_marl.parallel_env("u_trap"), "negotiated_apf", charge=0.1)
    with pytest.raises(ValueError, match="(?s)residual_charge.*applies to residual RL only"):
        TrainConfig(residual_charge=-0.1)
    with pytest.raises(ValueError, match="residual_charge"):
        TrainConfig(residual="negotiated_apf", residual_charge=0.1)


def test_the_residual_gate_hands_the_uav_to_its_base_near_what_it_could_hit():
    """ResidualGate: no authority within ``inner`` of an obstacle surface, a wall or a neighbour,
    full authority beyond ``outer``; a ResidualEnv flies exactly the base command where g = 0."""
    env = ResidualEnv(apf_marl.parallel_env("u_trap", max_steps=900), "negotiated_apf", alpha=0.5, gate=(30.0, 90.0))
    gate = env.gate
    obs, _ = env.reset(seed=0)
    raw = obs["uav_0"][:-3].copy()
    far = raw.copy()
    far[env.layout.obstacle_slice] = 0.0  # nothing sensed
    low, high = gate.low, gate.high
    far[S.POSITION:S.POSITION + 3] = (low + high) / 2
    assert gate.clearance(far) == pytest.approx(min((high - low) / 2))
    near_wall = far.copy()
    near_wall[S.POSITION] = low[0] + 10.0
    assert gate.clearance(near_wall) == pytest.approx(10.0) and gate(near_wall) == 0.0
    near_wall[S.POSITION] = low[0] + 60.0
    assert gate(near_wall) == pytest.approx(0.5)
    shares = []
    turn = np.array([0.0, 0.3, 0.0], dtype=np.float32)
    while env.agents:
        g = float(gate(obs["uav_0"][:-3]))
        base = obs["uav_0"][-3:]
        obs, _, _, _, infos = env.step({"uav_0": turn})
        applied = infos["uav_0"]["applied_action"][:3]
        np.testing.assert_allclose(applied, np.clip(base + 0.5 * g * turn, -1, 1), atol=1e-6)
        shares.append(g)
    shares = np.array(shares)
    assert (shares == 0).any() and (shares == 1).any() and ((shares > 0) & (shares < 1)).any()
    with pytest.raises(TrainConfigError, match="residual_gate: Value error, applies to residual RL only"):
        TrainConfig.parse({"residual_gate": [10, 50]})
    with pytest.raises(TrainConfigError, match="inner < outer"):
        TrainConfig.parse({"residual": "negotiated_apf", "residual_gate": [50, 10]})


@pytest.mark.parametrize("name,link", [("crossing_3uav", {"delay": 0.25, "drop": 0.1}), ("u_trap", {})])
def test_zero_residual_reproduces_the_base_controller_bit_for_bit(name, link):
    steps = 400
    env = apf_marl.parallel_env(name, max_steps=steps, link=link)
    base = run_episode(env, controllers.make("negotiated_apf", env), seed=7)
    wrapped = ResidualEnv(apf_marl.parallel_env(name, max_steps=steps, link=link), "negotiated_apf", alpha=0.7)
    obs, _ = wrapped.reset(seed=7)
    assert obs["uav_0"].shape == wrapped.observation_space("uav_0").shape
    trail = [wrapped.world.position.copy()]
    while wrapped.agents:
        obs, *_ = wrapped.step({a: np.zeros(3, dtype=np.float32) for a in wrapped.agents})
        trail.append(wrapped.world.position.copy())
    live = ~np.isnan(base.positions)
    np.testing.assert_array_equal(np.array(trail)[live], base.positions[live])
    assert len(trail) == base.steps + 1


def test_policy_features_are_bounded_and_rotation_invariant():
    env = apf_marl.parallel_env("complex_u_clutter")
    obs, _ = env.reset(seed=0)
    f = PolicyFeatures(env.layout, env.scenario)
    x = f(np.stack(list(obs.values())))
    assert x.shape == (len(obs), f.size) and x.dtype == np.float32 and np.isfinite(x).all()
    assert np.abs(x).max() <= 5.0
    # the goal straight ahead reads (1, 0, 0) whatever the world heading
    raw = np.zeros(env.layout.size, dtype=np.float32)
    for heading in (-2.0, 0.3, 3.0):
        raw[7] = heading
        raw[9:12] = (100 * np.cos(heading), 100 * np.sin(heading), 0.0)
        raw[12] = 100.0
        np.testing.assert_allclose(f(raw)[:3], [1.0, 0.0, 0.0], atol=1e-6)


def test_policy_features_pad_missing_neighbor_slots_as_empty_ones():
    """A policy trained with more neighbor slots than a scenario has sees those slots empty: the
    features of 3 UAVs with 2 slots padded to 5 equal the features of the same UAVs observed with
    5 slots (3 of them invalid)."""
    crossing = apf_marl.scenarios.load("crossing_3uav")
    narrow = apf_marl.parallel_env(crossing, observation={"neighbors": 2})
    wide = apf_marl.parallel_env(crossing, observation={"neighbors": 5})
    obs_n, _ = narrow.reset(seed=4)
    obs_w, _ = wide.reset(seed=4)
    padded = PolicyFeatures(narrow.layout, narrow.scenario, n_neighbors=5)
    plain = PolicyFeatures(wide.layout, wide.scenario)
    assert padded.size == plain.size
    np.testing.assert_array_equal(padded(np.stack(list(obs_n.values()))), plain(np.stack(list(obs_w.values()))))
    with pytest.raises(ValueError, match="fewer than the observation's 5"):
        PolicyFeatures(wide.layout, wide.scenario, n_neighbors=2)


def write_scenario(tmp_path: Path, spec: dict) -> str:
    path = tmp_path / f"{spec['name']}.yaml"
    path.write_text(yaml.safe_dump(spec))
    return str(path)


def test_smoke_ppo_and_residual_train_save_reload_evaluate(tmp_path):
    """2048 PPO steps and 1024 residual steps, under VecCheckNan, saved, reloaded and scored."""
    ppo = train(TrainConfig(scenario="single_uav_open", timesteps=2048, n_envs=2, n_steps=256, batch_size=256,
                            n_epochs=2, checkpoint_every=1024), tmp_path / "ppo", progress=False)
    crossing = write_scenario(tmp_path, scenario(
        name="short_crossing", max_steps=120,
        agents=[{"start": [-100.0, 0.0, 100.0], "goal": [100.0, 0.0, 100.0]},
                {"start": [0.0, -100.0, 100.0], "goal": [0.0, 100.0, 100.0]}],
        link={"delay": 0.1, "drop": 0.1}))
    res = train(TrainConfig(scenario=crossing, residual="negotiated_apf", timesteps=1024, n_envs=1, n_steps=256,
                            batch_size=128, n_epochs=2, log_std_init=-1.0, residual_gate=[20.0, 80.0]),
                tmp_path / "res", progress=False)
    for run in ("ppo", "res"):
        assert (tmp_path / run / "train_config.yaml").is_file()
        assert list((tmp_path / run / "logs").glob("events.out.tfevents.*"))
        assert (tmp_path / run / "logs" / "progress.csv").stat().st_size > 0
    assert sorted(p.name for p in (tmp_path / "ppo" / "checkpoints").iterdir()) == [
        "model_1024_steps.zip", "model_2048_steps.zip"]
    rows = evaluation.evaluate([f"ppo:{ppo}"], "single_uav_open", episodes=2, seed=0)
    assert [r["controller"] for r in rows] == [f"ppo:{ppo}"] * 2
    rows = evaluation.evaluate(["negotiated_apf", f"residual:{res}"], crossing, episodes=2, seed=0, workers=2)
    assert len(rows) == 4 and all(np.isfinite(r["path_length"]) for r in rows)
    with pytest.raises(controllers.ControllerError, match="trained as residual"):
        policies.make(f"ppo:{res}", apf_marl.parallel_env(crossing))
    with pytest.raises(controllers.ControllerError, match="trained with 0 obstacle slots, this scenario observes 8"):
        policies.make(f"ppo:{ppo}", apf_marl.parallel_env("u_trap"))
    # flown as residual:PATH it flies what the training env flies with the model's actions, gate included
    from stable_baselines3 import PPO

    model, wrapped = PPO.load(str(res)), ResidualEnv(apf_marl.parallel_env(crossing), "negotiated_apf", alpha=0.5,
                                                     gate=(20.0, 80.0))
    features = PolicyFeatures(wrapped.layout, wrapped.scenario, extra=3)
    obs, _ = wrapped.reset(seed=3)
    trail = [wrapped.world.position.copy()]
    while wrapped.agents:
        live = list(wrapped.agents)
        act, _ = model.predict(features(np.stack([obs[a] for a in live])), deterministic=True)
        obs, *_ = wrapped.step(dict(zip(live, act)))
        trail.append(wrapped.world.position.copy())
    env = apf_marl.parallel_env(crossing)
    flown = run_episode(env, policies.make(f"residual:{res}", env), seed=3)
    live = ~np.isnan(flown.positions)
    np.testing.assert_array_equal(np.array(trail)[live], flown.positions[live])
    # trained with a neighbor slot, it flies a single UAV (no slot) as one that hears nobody
    rows = evaluation.evaluate([f"residual:{res}"], "u_trap", episodes=1, seed=0, max_steps=100)
    assert np.isfinite(rows[0]["path_length"])


def test_ppo_learns_the_open_air_turn(tmp_path):
    """Fixed seed: 30 000 PPO steps on single_uav_open beat a random policy clearly."""
    config = TrainConfig(scenario="single_uav_open", timesteps=30_000, n_envs=8, n_steps=128, batch_size=256,
                         learning_rate=1e-3, log_std_init=-0.5, checkpoint_every=100_000, seed=0)
    model = train(config, tmp_path / "ppo", progress=False)
    learned = evaluation.evaluate([f"ppo:{model}"], "single_uav_open", episodes=8, seed=0)
    env = apf_marl.parallel_env("single_uav_open")
    random_success = []
    for k in range(8):
        obs, _ = env.reset(seed=evaluation.episode_seed(0, k))
        env.action_space("uav_0").seed(k)
        while env.agents:
            obs, _, term, _, infos = env.step({a: env.action_space(a).sample() for a in env.agents})
        random_success.append(infos["uav_0"]["goal_reached"])
    ppo_rate = np.mean([r["success"] for r in learned])
    assert np.mean(random_success) == 0.0
    assert ppo_rate >= 0.75, f"PPO success {ppo_rate:.2f} after 30k steps"
    with (tmp_path / "ppo" / "logs" / "progress.csv").open() as f:
        curve = [float(r["rollout/ep_rew_mean"]) for r in csv.DictReader(f) if r["rollout/ep_rew_mean"]]
    assert curve[-1] > curve[0] + 100


def test_train_resume_continues_from_the_newest_checkpoint(tmp_path):
    base = dict(scenario="single_uav_open", n_envs=1, n_steps=256, batch_size=128, n_epochs=1, checkpoint_every=512)
    train(TrainConfig(timesteps=1024, **base), tmp_path / "run", progress=False)
    with pytest.raises(TrainConfigError, match="already holds a run"):
        train(TrainConfig(timesteps=1024, **base), tmp_path / "run", progress=False)
    with pytest.raises(TrainConfigError, match="differ from the saved run in alpha"):
        train(TrainConfig(timesteps=2048, alpha=0.3, **base), tmp_path / "run", resume=True, progress=False)
    path = train(TrainConfig(timesteps=2048, **base), tmp_path / "run", resume=True, progress=False)
    from stable_baselines3 import PPO

    assert PPO.load(str(path)).num_timesteps == 2048
    assert (tmp_path / "run" / "checkpoints" / "model_2048_steps.zip").is_file()
    with (tmp_path / "run" / "logs" / "progress.csv").open() as f:  # one log of both parts
        logged = [r for r in csv.DictReader(f)]
    steps = [int(float(r["time/total_timesteps"])) for r in logged]
    elapsed = [float(r["time/time_elapsed"]) for r in logged]
    assert steps[0] <= 256 and steps[-1] == 2048 and steps == sorted(steps) and elapsed == sorted(elapsed)


def test_field_stream_separates_the_training_fields_of_stages_that_start_from_equal_step_counts():
    from apf_marl.training.trainer import make_vec_env, training_fields_seed

    stage = TrainConfig(scenario="train_fields_2km", seed=2)  # procedural: each seed its own fields
    assert training_fields_seed(stage, 0) == 2  # from scratch: the run's own seed
    # every run saved before field_stream existed keeps its fields (the value SeedSequence([2, 1 M]) gave)
    assert training_fields_seed(stage, 1_000_000) == 1379900011
    later = stage.model_copy(update={"field_stream": 5})
    assert training_fields_seed(later, 0) == 2 and training_fields_seed(later, 1_000_000) == 3254446657

    def first_observations(config):
        venv = make_vec_env(config.model_copy(update={"n_envs": 2}), seed=training_fields_seed(config, 1_000_000))
        return venv.reset()

    assert np.array_equal(first_observations(stage), first_observations(stage))
    assert not np.allclose(first_observations(stage), first_observations(later))
    with pytest.raises(ValueError, match="field_stream"):
        TrainConfig(field_stream=-1)


def test_init_from_starts_a_run_from_another_models_weights_and_records_them(tmp_path):
    import torch
    from stable_baselines3 import PPO

    from apf_marl.training.trainer import policy_sha256

    base = dict(scenario="single_uav_open", n_envs=1, n_steps=256, batch_size=128, n_epochs=1, checkpoint_every=512)
    first = train(TrainConfig(timesteps=512, **base), tmp_path / "a", progress=False)
    # the next stage: other rewards, and a learning rate too small to move the weights it starts from
    stage = TrainConfig(timesteps=256, learning_rate=1e-12, scenario_overrides={"rewards": {"time": -0.1}}, **base)
    second = train(stage, tmp_path / "b", progress=False, init_from=first)
    fresh = train(stage, tmp_path / "c", progress=False)

    def weights(path):
        return PPO.load(str(path)).policy.state_dict()

    earlier, started, own = weights(first), weights(second), weights(fresh)
    assert all(torch.allclose(earlier[k], started[k], atol=1e-6) for k in earlier)
    assert not all(torch.allclose(earlier[k], own[k], atol=1e-6) for k in earlier)
    record = json.loads((tmp_path / "b" / "init_from.json").read_text())
    assert record == {"init_from": str(first), "policy_sha256": policy_sha256(first), "its_agent_steps": 512}
    # reset_log_std: the same weights, but exploring at log σ = log_std_init
    quiet = train(stage.model_copy(update={"reset_log_std": True, "log_std_init": -3.0}), tmp_path / "q",
                  progress=False, init_from=first)
    hushed = weights(quiet)
    assert torch.allclose(hushed["log_std"], torch.full_like(hushed["log_std"], -3.0), atol=1e-6)
    assert not torch.allclose(earlier["log_std"], hushed["log_std"], atol=1e-3)
    assert all(torch.allclose(earlier[k], hushed[k], atol=1e-6) for k in earlier if k != "log_std")
    # refused, and the folder left as it was: another network, a resume, a missing file
    with pytest.raises(TrainConfigError, match="net_arch"):
        train(TrainConfig(timesteps=256, net_arch=[16], **base), tmp_path / "d", progress=False, init_from=first)
    assert not (tmp_path / "d").exists()
    with pytest.raises(TrainConfigError, match="only for a run's start"):
        train(TrainConfig(timesteps=1024, **base), tmp_path / "a", resume=True, progress=False, init_from=first)
    with pytest.raises(TrainConfigError, match="no model file"):
        train(stage, tmp_path / "e", progress=False, init_from=tmp_path / "nothing.zip")
    (tmp_path / "junk.zip").write_text("not a model")
    with pytest.raises(TrainConfigError, match="cannot be read as a ppo model"):
        train(stage, tmp_path / "e", progress=False, init_from=tmp_path / "junk.zip")
    assert not (tmp_path / "e").exists()


@pytest.mark.parametrize(
    "argv,message",
    [
        (["--scenario", "nowhere"], "nowhere"),
        (["--residual", "p_apf"], "residual: Value error, must be a scripted controller (a_apf, b_apf, dynamic_apf, im_apf, negotiated_apf, t_apf, v_formation), got 'p_apf'"),
        (["--algo", "dqn"], "invalid choice: 'dqn'"),
        (["--timesteps", "0"], "must be > 0"),
        (["--alpha", "3"], "alpha: Input should be less than or equal to 2"),
        (["--resume"], "holds no train_config.yaml and checkpoint"),
        (["--init-from", "nothing.zip"], "--init-from: no model file 'nothing.zip'"),
    ],
)
def test_train_cli_bad_input_is_one_line_and_exit_2(tmp_path, capsys, argv, message):
    with pytest.raises(SystemExit) as e:
        main(["train", "--out", str(tmp_path / "run"), "--no-progress", *argv])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert message in err[-1] and "Traceback" not in "\n".join(err)


def test_train_cli_bad_config_file_names_the_field(tmp_path, capsys):
    cfg = tmp_path / "bad.yaml"
    cfg.write_text("scenario: single_uav_open\nlearning_rte: 0.001\n")
    with pytest.raises(SystemExit) as e:
        main(["train", "--config", str(cfg), "--out", str(tmp_path / "run")])
    assert e.value.code == 2
    assert "learning_rte: Extra inputs are not permitted; allowed fields: algo, scenario" in capsys.readouterr().err


def test_scenario_overrides_patch_the_training_scenario_and_keep_the_rest():
    """A run's ``scenario_overrides`` reach both env routes and change only the keys they name."""
    from apf_marl.training.trainer import make_env, make_vec_env

    config = TrainConfig(scenario="single_uav_open", n_envs=2, max_steps=50,
                         scenario_overrides={"rewards": {"time": -0.5}, "link": {"drop": 0.25}})
    plain = apf_marl.parallel_env("single_uav_open").scenario
    for patched in (make_env(config).scenario, make_vec_env(config).vec.scenario):
        assert patched.rewards.time == -0.5 and patched.link.drop == 0.25 and patched.max_steps == 50
        assert patched.rewards.goal == plain.rewards.goal and patched.link.delay == plain.link.delay
    assert TrainConfig().scenario_arguments() == {}


def test_bad_scenario_overrides_name_the_field_and_write_nothing(tmp_path, capsys):
    bad = TrainConfig(scenario="single_uav_open", scenario_overrides={"rewards": {"tme": -1.0}})
    with pytest.raises(TrainConfigError, match="scenario_overrides: .*rewards.tme: unknown key; allowed keys: "
                                               "progress, .*time"):
        train(bad, tmp_path / "run", progress=False)
    assert not (tmp_path / "run").exists()
    with pytest.raises(TrainConfigError, match="scenario_overrides: .*max_steps has its own setting"):
        TrainConfig.parse({"scenario_overrides": {"max_steps": 10}})
    with pytest.raises(SystemExit) as e:
        main(["train", "--scenario", "single_uav_open", "--set", "rewards.tme=1",
              "--out", str(tmp_path / "cli"), "--no-progress"])
    assert e.value.code == 2 and "rewards.tme: unknown key" in capsys.readouterr().err
    assert not (tmp_path / "cli").exists()


def test_train_cli_set_adds_to_the_configs_overrides_and_saves_them(tmp_path):
    cfg = tmp_path / "run.yaml"
    cfg.write_text("scenario: single_uav_open\nn_envs: 1\nn_steps: 64\nbatch_size: 64\nn_epochs: 1\n"
                   "timesteps: 64\nscenario_overrides: {rewards: {time: -0.1, clearance: -2.0}}\n")
    assert main(["train", "--config", str(cfg), "--set", "rewards.time=-0.05", "--set", "link.drop=0.1",
                 "--out", str(tmp_path / "run"), "--no-progress"]) == 0
    saved = yaml.safe_load((tmp_path / "run" / "train_config.yaml").read_text())
    assert saved["scenario_overrides"] == {"rewards": {"time": -0.05, "clearance": -2.0}, "link": {"drop": 0.1}}


def test_eval_cli_rejects_a_missing_model(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main(["eval", "--controllers", "negotiated_apf,ppo:nothing/model.zip", "--scenario", "u_trap",
              "--episodes", "1", "--out", str(tmp_path)])
    assert e.value.code == 2
    assert "no model file 'nothing/model.zip'" in capsys.readouterr().err


def test_display_names_of_learned_and_reimplemented_controllers():
    assert controllers.display_name("residual:runs/res_a/model.zip") == "residual:res_a"
    assert controllers.display_name("ppo:runs/x/checkpoints/model_2048_steps.zip") == "ppo:x"
    assert controllers.display_name("a_apf") == "a_apf*" and controllers.display_name("t_apf") == "t_apf"


def test_a_config_file_cannot_name_a_model_to_load(tmp_path):
    """SB3 checkpoints unpickle code: only a path the user gives is loaded. A train_config.yaml (or
    configs/*.yaml) whose residual base names a model is refused by field."""
    from apf_marl.training.config import TrainConfig, TrainConfigError

    bad = tmp_path / "train_config.yaml"
    bad.write_text("residual: ppo:elsewhere/model.zip\n")
    with pytest.raises(TrainConfigError, match="residual: .*a config file cannot name a model to load"):
        TrainConfig.from_file(bad)
    assert TrainConfig.parse({"residual": "negotiated_apf[safety_margin=0]"}, "x").residual.startswith("negotiated")


def test_every_committed_training_config_parses_and_its_scenario_patch_fits():
    """A config declared before its runs must still read as they were trained; a renamed or
    retired setting would otherwise break only ``make rl-baselines``."""
    from apf_marl.training.config import TrainConfig

    paths = [p for p in sorted((Path(__file__).parents[1] / "configs").glob("*.yaml")) if p.name != "apf_seed000.yaml"]
    assert len(paths) > 30
    for path in paths:
        TrainConfig.from_file(path).training_scenario()


def step_charge(s, clearance: float, separation: float = np.inf, speed: float = 0.0) -> float:
    """The compiled step reward in scenario ``s`` of one UAV that neither moved nor turned, with
    its nearest obstacle surface ``clearance`` and its nearest neighbour ``separation`` away, at
    airspeed ``speed``."""
    from apf_marl.environment import compiled

    zero, position = np.zeros((1, 3)), np.zeros((1, 3))
    _, _, rewards = compiled.step_outcome(position + 100.0, position, np.array([separation]), np.array([[clearance]]),
                                          np.array([np.sqrt(3e4)]), zero, np.zeros(1, bool), np.zeros(1, bool),
                                          s.uav.speed[1] * s.dt, compiled.charge_zones(s),
                                          compiled.reward_weights(s.rewards), np.zeros(1), np.zeros(1),
                                          np.array([speed]))
    return float(rewards[0])


def test_overspeed_charges_the_speed_whose_turn_does_not_fit_in_the_clearance():
    """``rewards.overspeed: -2`` in train_fields_2km (ω_max 0.5 rad/s, v_max 20 m/s, L_safe 10 m):
    at 30 m from an obstacle a UAV may fly ω_max·(30 − 10) = 10 m/s uncharged; at 20 m/s it pays
    2·(20 − 10)/20 = 1 a step, at 10 m from the surface the whole 2; far away or slow, nothing.
    The Python reward and the compiled one agree."""
    from apf_marl import scenarios
    from apf_marl.environment import compiled
    from apf_marl.environment.rewards import overspeed_excess, step_rewards

    s = scenarios.load("train_fields_2km", rewards={"overspeed": -2.0})
    assert compiled.charge_zones(s)[2:] == (0.5, 20.0)
    assert compiled.charge_zones(scenarios.load("train_fields_2km", uav={"turn_rate": [0.1, 0.5]}))[2] == 0.0
    base = step_charge(s, 500.0, speed=0.0)
    assert step_charge(s, 30.0, speed=10.0) == pytest.approx(base)
    assert step_charge(s, 30.0, speed=20.0) == pytest.approx(base - 1.0)
    assert step_charge(s, 10.0, speed=20.0) == pytest.approx(step_charge(s, 10.0, speed=0.0) - 2.0)
    assert step_charge(s, 5.0, speed=20.0) == pytest.approx(step_charge(s, 5.0, speed=0.0) - 2.0)  # and clearance's
    assert step_charge(s, 500.0, speed=20.0) == pytest.approx(base)
    assert step_charge(s, np.inf, speed=20.0) == pytest.approx(base)
    assert step_charge(scenarios.load("train_fields_2km"), 10.0, speed=20.0) == pytest.approx(
        step_charge(scenarios.load("train_fields_2km"), 10.0, speed=0.0))  # off by default
    zones = compiled.charge_zones(s)
    python = step_rewards(s.rewards, np.zeros(2), np.zeros(2, bool), np.zeros(2, bool), np.zeros(2, bool),
                          np.zeros(2, bool), np.zeros(2, bool), np.zeros((2, 2)), np.zeros(2),
                          np.array([compiled.overspeed(20.0, 30.0, zones), compiled.overspeed(20.0, 10.0, zones)]))
    assert python == pytest.approx([-1.0, -2.0])
    speeds, nearest = np.array([20.0, 20.0, 10.0, 20.0, 20.0]), np.array([30.0, 10.0, 30.0, 500.0, np.inf])
    np.testing.assert_array_equal(overspeed_excess(speeds, nearest, *zones[:1], *zones[2:]),
                                  [compiled.overspeed(v, d, zones) for v, d in zip(speeds, nearest)])


def test_a_buffer_beyond_l_safe_widens_only_the_charged_zone():
    """``scenario_overrides: {uav: {safe_distance: 15}}`` (the buffer stages of baselines/rl): the
    training scenario charges a step 12 m from an obstacle or a neighbour, which the 10 m zone does
    not, while the scored scenario keeps L_safe = 10 m and the config keeps the geodesic margin."""
    from apf_marl import scenarios
    from apf_marl.training.config import TrainConfig

    config = TrainConfig.from_file(Path(__file__).parents[1] / "configs" / "ppo_mc5km_rays_geodesic_stage5_buffer15.yaml")
    wide, plain = config.training_scenario(), scenarios.load(config.scenario)
    assert (wide.uav.safe_distance, plain.uav.safe_distance) == (15.0, 10.0)
    assert scenarios.load("monte_carlo_5km").uav.safe_distance == 10.0 and config.geodesic_margin == 10.0

    clear = step_charge(wide, 16.0)
    assert step_charge(wide, 12.0) == pytest.approx(clear - 30.0)  # the buffer is charged
    assert step_charge(plain, 12.0) == pytest.approx(step_charge(plain, 16.0))  # 10 m: not
    swarm = TrainConfig.from_file(Path(__file__).parents[1] / "configs"
                                  / "ppo_swarm_mc5km_rays_course20_stage4_buffer15.yaml").training_scenario()
    assert step_charge(swarm, 100.0, 12.0) == pytest.approx(step_charge(swarm, 100.0, 16.0) - 10.0)


def test_rewards_buffer_and_intrusion_charge_two_tiers_and_leave_l_safe_alone():
    """``rewards: {buffer: 15, clearance: -30, intrusion: -30}``: a step 12 m from an obstacle
    pays the buffer's charge, one 8 m away that and the inner tier's, one 16 m away neither; the
    UAV's L_safe, which scoring reads, stays 10 m (a buffer set through ``uav.safe_distance``
    moves both zones)."""
    from apf_marl import scenarios
    from apf_marl.environment import compiled

    s = scenarios.load("train_fields_2km")
    tiers = scenarios.load("train_fields_2km", rewards={"clearance": -30.0, "buffer": 15.0, "intrusion": -30.0})
    assert tiers.uav.safe_distance == 10.0 and compiled.charge_zones(tiers)[:2] == (10.0, 15.0)
    assert compiled.charge_zones(s)[:2] == (10.0, 10.0)

    assert step_charge(tiers, 12.0) == pytest.approx(step_charge(tiers, 16.0) - 30.0)
    assert step_charge(tiers, 8.0) == pytest.approx(step_charge(tiers, 16.0) - 60.0)
    # without the inner tier, rewards.buffer charges the steps that uav.safe_distance did
    buffer = scenarios.load("train_fields_2km", rewards={"clearance": -30.0, "buffer": 15.0})
    moved = scenarios.load("train_fields_2km", uav={"safe_distance": 15.0}, rewards={"clearance": -30.0})
    for d in (5.0, 9.0, 12.0, 14.9, 15.1, 30.0):
        assert step_charge(buffer, d) == step_charge(moved, d)


def test_the_rl_report_takes_the_interquartile_mean_across_seeds():
    """rliable's IQM of per-seed rates, with an interval inside the seeds' range."""
    pytest.importorskip("rliable")
    from apf_marl.rl_report import across_seeds

    iqm, lo, hi = across_seeds([0.2, 0.4, 0.9, 0.5], reps=500)
    assert iqm == pytest.approx(0.45)  # the middle two of four
    assert 0.2 <= lo <= iqm <= hi <= 0.9


def test_the_rl_reports_interval_does_not_depend_on_numpys_global_generator():
    """rliable resamples from NumPy's global generator; the report seeds it for the call, so the
    same rates give the same interval whatever state the caller left it in, and leaves it as it was."""
    pytest.importorskip("rliable")
    from apf_marl.rl_report import across_seeds

    rates = [0.857, 0.867, 0.947, 0.887, 0.967, 0.81]
    intervals = []
    for state in (1, 2, 3):
        np.random.seed(state)  # noqa: NPY002 (the legacy global generator rliable draws from)
        before = np.random.get_state()[1].copy()  # noqa: NPY002
        intervals.append(across_seeds(rates, reps=300))
        assert (np.random.get_state()[1] == before).all()  # noqa: NPY002
    assert intervals[0] == intervals[1] == intervals[2]


def test_the_rl_report_counts_the_stage_a_run_started_from_in_its_budget(tmp_path):
    from apf_marl.rl_report import _steps, _wall_time

    def run(name, rows):
        (tmp_path / name / "logs").mkdir(parents=True)
        lines = ["time/total_timesteps,time/time_elapsed"] + [f"{k},{t}" for k, t in rows]
        (tmp_path / name / "logs" / "progress.csv").write_text("\n".join(lines) + "\n")
        return tmp_path / name

    first = run("a_seed0", [(1000, 10), (2000, 20), (3000, 30)])
    later = run("b_seed0", [(500, 4), (1000, 9)])
    assert (_steps(later), _wall_time(later)) == (1000, 9)
    record = {"init_from": str(first / "checkpoints" / "model_2000_steps.zip"), "policy_sha256": "", "its_agent_steps": 2000}
    (later / "init_from.json").write_text(json.dumps(record))
    assert (_steps(later), _wall_time(later)) == (3000, 29)  # 1000 + 2000 steps, 9 s + the first run's 20 s to 2000
    # a third stage counts both earlier ones
    third = run("c_seed0", [(700, 5)])
    record = {"init_from": str(later / "checkpoints" / "model_1000_steps.zip"), "policy_sha256": "", "its_agent_steps": 1000}
    (third / "init_from.json").write_text(json.dumps(record))
    assert (_steps(third), _wall_time(third)) == (3700, 34)  # 700 + 1000 + 2000 steps, 5 + 9 + 20 s


def test_the_rl_report_meets_a_bar_only_when_the_interval_clears_it():
    from apf_marl.rl_report import beats_verdict

    assert beats_verdict(0.6, 0.52, 0.7, 0.5).startswith("**met** (60.0 %, 95 % CI [52.0, 70.0])")
    assert beats_verdict(0.57, 0.35, 0.76, 0.49) == (
        "**not met**: the IQM, 57.0 %, is above it but its 95 % CI [35.0, 76.0] reaches below")
    assert beats_verdict(0.4, 0.3, 0.5, 0.49).startswith("**not met** (40.0 %")


def test_the_rl_report_scores_a_swarm_method_beside_the_apfs_of_the_same_fields(tmp_path):
    """The swarm section reads ``<run>_test_n<N>`` and ``swarm_<N>`` and keeps only the APF rows
    of the fields the learned seeds flew; it counts UAV–UAV collisions per seed for the target,
    and pairs a residual seed with the base controller its ``train_config.yaml`` names."""
    pytest.importorskip("rliable")
    from apf_marl.rl_report import swarm_method_section

    scenario = apf_marl.scenarios.load("monte_carlo_5km_swarm", **{"generator": {"type": "monte_carlo_5km_swarm_v1",
                                                                                "n_uavs": 3}}, max_steps=40)
    path = tmp_path / "swarm3.yaml"
    path.write_text(yaml.safe_dump(scenario.model_dump(mode="json")))
    apf = evaluation.evaluate(["t_apf", "negotiated_apf"], str(path), 3, seed=1, out=tmp_path / "apfs" / "swarm_8")
    learned = [{**r, "controller": f"ppo:{tmp_path}/run_seed{k}/model.zip"} for k in range(3)
               for r in apf if r["controller"] == "t_apf" and r["episode"] < 2]
    learned[0]["collisions_uav"] = 1
    (tmp_path / "rl" / "run_test_n8").mkdir(parents=True)
    evaluation.write_episodes(tmp_path / "rl" / "run_test_n8" / "episodes.csv", learned)
    text = swarm_method_section(tmp_path / "rl", "run", [], tmp_path / "apfs")
    assert "N = 8, 2 fields" in text and "UAV–UAV collisions per seed 1, 0, 0" in text
    assert "N = 4: not scored." in text and "**not met**" in text
    assert text.count("| 8 | t_apf |") == 1 and text.count("| 8 | negotiated_apf |") == 1
    assert text.count("| 8 | ppo:run_seed") == 6  # each seed in the swarm table and in the pairs
    assert "against its base controller" not in text
    residual = [{**r, "controller": f"residual:{tmp_path}/res_seed0/model.zip"} for r in apf
                if r["controller"] == "negotiated_apf"]
    (tmp_path / "rl" / "res_test_n8").mkdir()
    evaluation.write_episodes(tmp_path / "rl" / "res_test_n8" / "episodes.csv", residual)
    text = swarm_method_section(tmp_path / "rl", "res", [], tmp_path / "apfs")
    assert "against its base controller" not in text  # no train_config.yaml: the base is unknown
    (tmp_path / "res_seed0").mkdir()
    (tmp_path / "res_seed0" / "train_config.yaml").write_text("residual: negotiated_apf\n")
    text = swarm_method_section(tmp_path / "rl", "res", [], tmp_path / "apfs")
    assert "each residual seed against its base controller" in text and "Δ heading change" in text


def test_the_rl_report_pairs_a_swarm_stage_with_its_ablation_by_the_uavs_at_their_goal(tmp_path, monkeypatch):
    """``SWARM_ABLATION_OF`` pairs seed k of a swarm method with seed k of its ablation on the same
    fields: the per-mission difference in UAVs at their goal with its interval, the missions with
    more / fewer, and both sides' UAV–UAV collisions."""
    pytest.importorskip("rliable")
    from apf_marl import rl_report

    apf = evaluation.evaluate(["t_apf"], "monte_carlo_5km", 3, seed=1, max_steps=40)
    rl = tmp_path / "rl"
    for method, extra in (("new", 2), ("old", 0)):
        rows = [{**r, "controller": f"ppo:{rl}/{method}_seed{k}/model.zip", "agents": 8,
                 "agents_succeeded": 3 + (extra if k == 0 else 0), "collisions_uav": 1 if method == "old" else 0}
                for k in range(2) for r in apf]
        (rl / f"{method}_test_n8").mkdir(parents=True)
        evaluation.write_episodes(rl / f"{method}_test_n8" / "episodes.csv", rows)
    monkeypatch.setattr(rl_report, "SWARM_ABLATION_OF", {"new": "old"})
    text = rl_report.swarm_method_section(rl, "new", [], tmp_path / "no_apfs")
    assert "Against its ablation `old`" in text
    assert "| 8 | ppo:new_seed0 | ppo:old_seed0 | 3 | +2.00 [+2.00, +2.00] | 3 / 0 | 0 / 3 |" in text
    assert "| 8 | ppo:new_seed1 | ppo:old_seed1 | 3 | +0.00 [+0.00, +0.00] | 0 / 0 | 0 / 3 |" in text
    assert "Against its ablation" not in rl_report.swarm_method_section(rl, "old", [], tmp_path / "no_apfs")


def test_the_rl_report_pairs_a_method_with_its_ablation_and_names_its_kept_checkpoints(tmp_path, monkeypatch):
    """``ABLATION_OF`` pairs seed k of a method with seed k of its ablation (McNemar on safe
    success); a seed folder with ``selection.json`` lists the checkpoint ``apf-marl select`` kept;
    a swarm size scored with one seed gives that seed's rates, not an IQM."""
    pytest.importorskip("rliable")
    from apf_marl import rl_report

    apf = evaluation.evaluate(["t_apf", "negotiated_apf"], "monte_carlo_5km", 3, seed=1, max_steps=40)
    rl = tmp_path / "rl"
    runs = []
    for method in ("new", "old"):
        rows = [{**r, "controller": f"ppo:{rl}/{method}_seed{k}/model.zip"} for k in range(3)
                for r in apf if r["controller"] == "t_apf"]
        if method == "new":
            rows[0]["safe_success"] = not rows[0]["safe_success"]
        (rl / f"{method}_test").mkdir(parents=True)
        evaluation.write_episodes(rl / f"{method}_test" / "episodes.csv", rows)
    for k in range(3):
        run = rl / f"new_seed{k}"
        (run / "logs").mkdir(parents=True)
        (run / "logs" / "progress.csv").write_text("time/time_elapsed,time/total_timesteps\n60,2000\n")
        runs.append(run)
    (runs[0] / "selection.json").write_text(json.dumps(
        {"chosen_steps": 1000, "development_fields": 40, "safe_successes": {"1000": 30, "2000": 20}}))
    monkeypatch.setattr(rl_report, "ABLATION_OF", {"new": "old"})
    text = rl_report.method_section(rl, "new", runs, apf)
    assert "Against its ablation `old`" in text
    assert text.count("| ppo:new_seed") == 3 + 3 + 6  # the results table, the ablation pairs, the APF pairs
    assert "| ppo:new_seed1 | ppo:old_seed1 | 3 | 0 | 0 | 1 |" in text
    assert "seed 0 1,000 (1 k: 30, 2 k: 20)" in text and "40 development fields" in text
    assert "Against its ablation" not in rl_report.method_section(rl, "old", runs, apf)

    one = [{**r, "controller": f"ppo:{rl}/one_seed2/model.zip"} for r in apf if r["controller"] == "t_apf"]
    (rl / "one_test_n16").mkdir()
    evaluation.write_episodes(rl / "one_test_n16" / "episodes.csv", one)
    text = rl_report.swarm_method_section(rl, "one", [], tmp_path / "no_apfs")
    assert "(ppo:one_seed2 only)" in text and "IQM" not in text.split("N = 16")[1]


def test_the_rl_report_pairs_replicated_seeds_with_the_ablation_rows_of_the_replication(tmp_path, monkeypatch):
    """A method flown with seeds 0 and 3 (seed 3 under ``replication/``) is paired seed by seed
    with its ablation's rows from both ``<ablation>_test`` and ``<ablation>_replication_test``,
    and its budget counts only the runs its test rows fly."""
    pytest.importorskip("rliable")
    from apf_marl import rl_report

    apf = evaluation.evaluate(["t_apf", "negotiated_apf"], "monte_carlo_5km", 3, seed=1, max_steps=40)
    rl = tmp_path / "rl"
    t_apf = [r for r in apf if r["controller"] == "t_apf"]

    def scored(folder, runs):
        (rl / folder).mkdir(parents=True)
        evaluation.write_episodes(rl / folder / "episodes.csv",
                                  [{**r, "controller": f"ppo:{run}/model.zip"} for run in runs for r in t_apf])

    scored("new_test", [rl / "new_seed0", rl / "replication" / "new_seed3"])
    scored("old_test", [rl / "old_seed0"])
    scored("old_replication_test", [rl / "replication" / "old_seed3"])
    runs = []
    for run in (rl / "new_seed0", rl / "new_seed1", rl / "replication" / "new_seed3"):
        (run / "logs").mkdir(parents=True)
        (run / "logs" / "progress.csv").write_text("time/time_elapsed,time/total_timesteps\n60,2000\n")
        runs.append(run)
    monkeypatch.setattr(rl_report, "ABLATION_OF", {"new": "old"})
    text = rl_report.method_section(rl, "new", runs, apf)
    assert "| ppo:new_seed0 | ppo:old_seed0 | 3 | 0 | 0 | 1 |" in text
    assert "| ppo:new_seed3 | ppo:old_seed3 | 3 | 0 | 0 | 1 |" in text
    assert "- Budget: 2,000, 2,000 agent-steps" in text  # seed 1 trained but was not flown


def test_the_rl_report_scores_a_sampled_flight_of_another_methods_runs_against_their_mean_flight(tmp_path,
                                                                                                  monkeypatch):
    """A method of :data:`RUNS_OF` flies another method's run folders (here with sampled actions):
    its budget is theirs, and its ablation pairs are the same seeds flown by their mean action."""
    pytest.importorskip("rliable")
    from apf_marl import rl_report

    apf = evaluation.evaluate(["t_apf", "negotiated_apf"], "monte_carlo_5km", 3, seed=1, max_steps=40)
    rl = tmp_path / "rl"
    t_apf = [r for r in apf if r["controller"] == "t_apf"]
    for folder, options in (("new_test", ""), ("new_sampled_test", "[deterministic=false]")):
        (rl / folder).mkdir(parents=True)
        evaluation.write_episodes(rl / folder / "episodes.csv", [
            {**r, "controller": f"ppo:{rl}/{run}/model.zip{options}"} for run in ("new_seed0", "replication/new_seed3")
            for r in t_apf])
    for run in (rl / "new_seed0", rl / "replication" / "new_seed3"):
        (run / "logs").mkdir(parents=True)
        (run / "logs" / "progress.csv").write_text("time/time_elapsed,time/total_timesteps\n60,2000\n")
    monkeypatch.setattr(rl_report, "RUNS_OF", {"new_sampled": ("new", "[deterministic=false]")})
    monkeypatch.setattr(rl_report, "ABLATION_OF", {"new_sampled": "new"})
    runs = rl_report.seed_runs(rl, rl_report.RUNS_OF["new_sampled"][0])
    assert runs == [rl / "new_seed0", rl / "replication" / "new_seed3"] and rl_report.seed_runs(rl, "new_sampled") == []
    text = rl_report.method_section(rl, "new_sampled", runs, apf)
    assert "### `new_sampled`: 2 training seeds" in text and "- Budget: 2,000, 2,000 agent-steps" in text
    assert "| ppo:new_seed3[deterministic=false] | ppo:new_seed3 | 3 | 0 | 0 | 1 |" in text
    # fields nobody looked at, both flights in one folder: each is scored as its own method, paired seed by seed
    fresh = [{**r, "seed": 9} for folder in ("new_test", "new_sampled_test")
             for r in evaluation.read_episodes(rl / folder / "episodes.csv")]
    (rl / "fresh").mkdir()
    evaluation.write_episodes(rl / "fresh" / "episodes.csv", fresh)
    text = rl_report.fresh_fields_section(rl, "fresh")
    assert "- `new_sampled`: safe success IQM" in text and "- `new`: safe success IQM" in text
    assert "| ppo:new_seed0[deterministic=false] | ppo:new_seed0 | 3 | 0 | 0 | 1 |" in text


def test_the_rl_report_pairs_a_single_uav_residual_with_its_base_controller(tmp_path):
    """A residual seed's rows are compared with the base its ``train_config.yaml`` names, on the
    same fields: McNemar and the paired differences in path, energy and heading change."""
    pytest.importorskip("rliable")
    from apf_marl import rl_report

    apf = evaluation.evaluate(["t_apf", "negotiated_apf", "im_apf"], "monte_carlo_5km", 2, seed=1, max_steps=40)
    rl = tmp_path / "rl"
    rows = [{**r, "controller": f"residual:{rl}/res_seed{k}/model.zip"} for k in range(3)
            for r in apf if r["controller"] == "im_apf"]
    (rl / "res_test").mkdir(parents=True)
    evaluation.write_episodes(rl / "res_test" / "episodes.csv", rows)
    assert "against its base controller" not in rl_report.method_section(rl, "res", [], apf)  # base unknown
    for k in range(3):
        (rl / f"res_seed{k}").mkdir()
        (rl / f"res_seed{k}" / "train_config.yaml").write_text("residual: im_apf\n")
    text = rl_report.method_section(rl, "res", [], apf)
    assert "Each residual seed against its base controller (im_apf)" in text and "Δ heading change" in text
    assert text.count("| residual:res_seed") == 3 + 6 + 3  # results, the T-APF/negotiated pairs, the base pairs


def test_the_bounds_features_see_the_walls_floor_and_ceiling_in_the_heading_frame():
    """Far from every face the wall vectors are 0; at 100 m from the east wall, heading north,
    the east wall lies to the right (−y) at proximity 1 − 100/ρ0; floor and ceiling read
    min(d, ρ0)/ρ0.  Off by default, so runs saved before it load unchanged."""
    env = apf_marl.parallel_env("monte_carlo_5km")
    env.reset(seed=0)
    plain = PolicyFeatures(env.layout, env.scenario)
    f = PolicyFeatures(env.layout, env.scenario, bounds=True)
    assert f.size == plain.size + 10
    raw = np.zeros((2, env.layout.size), dtype=np.float32)
    raw[:, 12] = 100.0  # a goal distance
    raw[0, 0:3] = (2500.0, 2500.0, 100.0)  # the middle of the field, 100 m up
    raw[1, 0:3] = (4900.0, 2500.0, 500.0)  # 100 m from the east wall and from the ceiling
    raw[:, 7] = np.pi / 2  # heading north
    block = f(raw)[:, plain.size:]
    rho = env.scenario.uav.sensing_range
    np.testing.assert_allclose(block[0, :8], 0.0, atol=1e-7)
    np.testing.assert_allclose(block[0, 8:], [100.0 / rho, 1.0], atol=1e-6)
    east = block[1, 2:4]  # the +x wall, in the frame of a UAV heading +y: to its right
    np.testing.assert_allclose(east, [0.0, -(1.0 - 100.0 / rho)], atol=1e-6)
    np.testing.assert_allclose(block[1, 8:], [1.0, 100.0 / rho], atol=1e-6)
    np.testing.assert_array_equal(f(raw)[:, :plain.size], plain(raw))
    assert TrainConfig().bounds_features is False


def test_learning_curves_across_seeds_draw_the_mean_and_range(tmp_path):
    """Two seeds logged at different steps: one figure, interpolated onto a common grid."""
    pytest.importorskip("matplotlib")
    from apf_marl import plots

    runs = []
    for k, steps in enumerate(([1000, 2000, 3000], [1500, 2500, 3500])):
        logs = tmp_path / f"seed{k}" / "logs"
        logs.mkdir(parents=True)
        lines = ["time/total_timesteps,rollout/ep_rew_mean,rollout/success_rate"]
        lines += [f"{s},{s / 100 + k},{0.1 * i}" for i, s in enumerate(steps)]
        (logs / "progress.csv").write_text("\n".join(lines) + "\n")
        runs.append(tmp_path / f"seed{k}")
    out = plots.learning_curves_across_seeds({"ppo": runs}, tmp_path / "spread.png")
    assert out.stat().st_size > 1000


def test_a_linear_learning_rate_falls_toward_zero_over_the_run_and_across_a_resume(tmp_path):
    config = TrainConfig(scenario="single_uav_open", n_envs=1, n_steps=256, batch_size=128, n_epochs=1,
                         checkpoint_every=1024, timesteps=2048, learning_rate=1e-3, learning_rate_schedule="linear")

    def rates(run: Path) -> list[tuple[int, float]]:
        with (run / "logs" / "progress.csv").open() as f:
            return [(int(float(r["time/total_timesteps"])), float(r["train/learning_rate"]))
                    for r in csv.DictReader(f) if r["train/learning_rate"]]

    train(config, tmp_path / "whole", progress=False)
    whole = rates(tmp_path / "whole")
    # SB3 logs each update's rate in the next rollout's row: 1e-3 · (1 − steps before the update / 2048)
    assert [rate for _, rate in whole] == pytest.approx([1e-3 * (1 - (steps - 256) / 2048) for steps, _ in whole])
    assert whole[-1] == (2048, pytest.approx(1e-3 * 256 / 2048))
    # a run stopped after its checkpoint at 1024 steps resumes on the same line
    train(config, tmp_path / "cut", progress=False)
    for path in ("model.zip", "checkpoints/model_2048_steps.zip"):
        (tmp_path / "cut" / path).unlink()
    train(config, tmp_path / "cut", resume=True, progress=False)
    cut, line = rates(tmp_path / "cut"), dict(whole)
    assert [steps for steps, _ in cut] == [512, 768, 1024, 1536, 1792, 2048]  # a resumed log starts with a rollout
    assert [rate for _, rate in cut] == pytest.approx([line[steps] for steps, _ in cut])
    with pytest.raises(TrainConfigError, match="learning_rate_schedule: Input should be 'constant' or 'linear'"):
        TrainConfig.parse({"learning_rate_schedule": "cosine"})


def test_state_dependent_exploration_holds_its_noise_between_draws_and_the_mean_flies_the_evaluation(tmp_path):
    """use_sde: the noise is a function of the state, redrawn every sde_sample_freq steps, so one
    observation gets one action until the next draw; a fresh draw moves it; eval flies the mean."""
    import torch

    config = TrainConfig(scenario="single_uav_open", timesteps=512, n_envs=1, n_steps=256, batch_size=128,
                         n_epochs=1, checkpoint_every=512, use_sde=True, sde_sample_freq=8, log_std_init=-2.0)
    path = train(config, tmp_path / "sde", progress=False)
    from stable_baselines3 import PPO

    model = PPO.load(str(path), device="cpu")
    assert model.use_sde and model.sde_sample_freq == 8 and model.policy.use_sde
    obs = torch.as_tensor(np.random.default_rng(0).uniform(-1, 1, (1,) + model.observation_space.shape),
                          dtype=torch.float32)
    with torch.no_grad():
        model.policy.reset_noise(1)
        first, again = model.policy(obs)[0], model.policy(obs)[0]
        model.policy.reset_noise(1)
        redrawn = model.policy(obs)[0]
    assert torch.equal(first, again) and not torch.equal(first, redrawn)
    # the flown action is SB3's deterministic prediction, bit for bit (policy.py computes it directly)
    env = apf_marl.parallel_env("single_uav_open")
    controller = policies.make(f"ppo:{path}", env)
    observations = np.random.default_rng(1).uniform(-500, 500, (64, env.layout.size))
    np.testing.assert_array_equal(controller.act_batch(observations, ["uav_0"] * 64)[:, :3],
                                  model.predict(controller.features(observations), deterministic=True)[0])
    with pytest.raises(controllers.ControllerError, match="deterministic=false is not available for a gSDE policy"):
        policies.make(f"ppo:{path}[deterministic=false]", env)  # its noise lives in SB3's state
    flown = [evaluation.evaluate([f"ppo:{path}"], "single_uav_open", episodes=1, seed=0)[0] for _ in range(2)]
    assert [(r["path_length"], r["steps"], r["energy"]) for r in flown] == [
        (flown[0]["path_length"], flown[0]["steps"], flown[0]["energy"])] * 2
    with pytest.raises(TrainConfigError, match="sde_sample_freq: Value error, applies with use_sde: true only"):
        TrainConfig.parse({"sde_sample_freq": 4})
    with pytest.raises(TrainConfigError, match="sde_sample_freq: Value error, must be a positive number"):
        TrainConfig.parse({"use_sde": True, "sde_sample_freq": 0})


def test_the_rl_report_re_scores_methods_on_fresh_fields_beside_their_test_rows(tmp_path, monkeypatch):
    """A ``FRESH_FIELDS`` folder groups its learned controllers by method, gives each method's IQM
    there beside its IQM on the test fields, pairs every seed with the negotiated APF of the same
    run and, seed by seed, a stage with the stage it started from when both were flown."""
    pytest.importorskip("rliable")
    from apf_marl import rl_report

    apf = evaluation.evaluate(["t_apf", "negotiated_apf"], "monte_carlo_5km", 3, seed=7, max_steps=40)
    neg = [r for r in apf if r["controller"] == "negotiated_apf"]
    rl = tmp_path / "rl"
    rows = [{**r, "safe_success": True} if r["controller"] == "negotiated_apf" else r for r in apf]  # bar: 95 %
    for method, passed in (("new", 3), ("old", 1)):
        for k in range(3):
            rows += [{**r, "controller": f"ppo:{rl}/{method}_seed{k}/model.zip", "safe_success": e < passed}
                     for e, r in enumerate(neg)]
    (rl / "fresh").mkdir(parents=True)
    evaluation.write_episodes(rl / "fresh" / "episodes.csv", rows)
    test = [{**r, "controller": f"ppo:{rl}/new_seed{k}/model.zip", "safe_success": False} for k in range(3) for r in neg]
    (rl / "new_test").mkdir()
    evaluation.write_episodes(rl / "new_test" / "episodes.csv", test)
    monkeypatch.setattr(rl_report, "ABLATION_OF", {"new": "old"})
    text = rl_report.fresh_fields_section(rl, "fresh")
    assert "3 fields of master seed 7" in text
    assert "`new`: safe success IQM **100.0 %**" in text and "; on the test fields 0.0 %" in text
    assert "**inside**" in text.split("`new`")[1] and "**outside**" in text.split("`old`")[1]
    assert "`old`: safe success IQM **33.3 %**" in text and "; on the test fields" not in text.split("`old`")[1]
    assert text.count("| ppo:new_seed") == 3 + 3 + 3  # the results table, the APF pairs, the stage pairs
    assert "| ppo:new_seed2 | ppo:old_seed2 | 3 | 2 | 0 | 0.5 |" in text


def test_critic_warmup_trains_the_value_function_alone_until_its_agent_steps(tmp_path):
    """With ``critic_warmup`` the updates before that many agent-steps leave the policy network,
    the action head and log σ as they started while the value network learns; the updates after
    it move the actor too."""
    import torch
    from stable_baselines3 import PPO

    base = dict(scenario="single_uav_open", n_envs=1, n_steps=256, batch_size=128, n_epochs=1, checkpoint_every=512)
    first = train(TrainConfig(timesteps=256, **base), tmp_path / "a", progress=False)
    start = PPO.load(str(first)).policy.state_dict()
    frozen = train(TrainConfig(timesteps=512, critic_warmup=10**6, **base), tmp_path / "b", progress=False,
                   init_from=first)
    warmed = train(TrainConfig(timesteps=512, critic_warmup=256, **base), tmp_path / "c", progress=False,
                   init_from=first)
    actor = ("mlp_extractor.policy_net", "action_net", "log_std")
    for path, actor_moved in ((frozen, False), (warmed, True)):
        after = PPO.load(str(path)).policy.state_dict()
        same = {k: torch.equal(start[k], after[k]) for k in start}
        assert all(same[k] != actor_moved for k in same if k.startswith(actor))
        assert not any(same[k] for k in same if k.startswith(("mlp_extractor.value_net", "value_net")))
    with pytest.raises(ValueError, match="(?s)critic_warmup.*applies to algo ppo only"):
        TrainConfig(algo="recurrent_ppo", critic_warmup=1000)


def test_normalize_advantage_false_trains_on_the_raw_advantages(tmp_path):
    """``normalize_advantage: false`` reaches SB3's PPO (saved with the model), and with
    ``mask_padding`` the mask leaves the real samples' advantages as GAE computed them."""
    from stable_baselines3 import PPO

    from apf_marl.training.padding_mask import mask_padding

    base = dict(scenario="single_uav_open", n_envs=1, n_steps=128, batch_size=64, n_epochs=1, checkpoint_every=512)
    raw = train(TrainConfig(timesteps=128, normalize_advantage=False, **base), tmp_path / "raw", progress=False)
    usual = train(TrainConfig(timesteps=128, **base), tmp_path / "usual", progress=False)
    assert PPO.load(str(raw)).normalize_advantage is False and PPO.load(str(usual)).normalize_advantage is True
    adv, ret, val = np.arange(6.0).reshape(3, 2), np.ones((3, 2)), np.full((3, 2), 7.0)
    pad = np.array([[False, True], [False, False], [True, False]])
    mask_padding(adv, ret, val, pad, normalise=False)
    assert adv[~pad].tolist() == [0.0, 2.0, 3.0, 5.0] and adv[pad].tolist() == [0.0, 0.0]


def test_a_residual_flies_on_a_subset_of_its_trained_channels_when_its_spec_says_so(tmp_path):
    """``residual:PATH[channels=speed+turn]``: the climb slot is the base's, speed and turn are the
    residual's as trained; the option's names and its kinds are checked, and a table keeps it apart."""
    pytest.importorskip("stable_baselines3")
    model = Path(__file__).resolve().parent.parent / "baselines" / "rl" / "residual_swarm_mc5km_seed0" / "model.zip"
    env = apf_marl.parallel_env("monte_carlo_5km_swarm")
    obs, _ = env.reset(seed=evaluation.SPLITS["development"])
    agents = list(env.agents)
    batch = np.stack([obs[a] for a in agents])
    full = policies.make(f"residual:{model}", env)
    two = policies.make(f"residual:{model}[channels=speed+turn]", env)
    base = controllers.make("negotiated_apf", env)
    assert two.name == f"residual:{model}[channels=speed+turn]"
    want_full, want_two, want_base = (c.act_batch(batch, agents) for c in (full, two, base))
    np.testing.assert_array_equal(want_two[:, 2], want_base[:, 2])
    np.testing.assert_array_equal(want_two[:, :2], want_full[:, :2])
    assert not np.array_equal(want_full[:, :2], want_base[:, :2])  # the residual does correct v, ω here
    again = policies.make(f"residual:{model}[channels=speed+turn]", env)  # outputs + combine = act_batch
    np.testing.assert_array_equal(again.combine(batch, *again.outputs(batch, agents))[:, :3], want_two[:, :3])
    assert controllers.display_name(two.name) == "residual:residual_swarm_mc5km_seed0[channels=speed+turn]"
    for spec, message in [(f"residual:{model}[channels=yaw]", "choose one or more of speed, turn, climb"),
                          (f"residual:{model}[alpha=0.1]", "takes the options channels=NAME"),
                          (f"ppo:{model}[channels=speed]", r"channels= applies to residual:PATH only")]:
        with pytest.raises(controllers.ControllerError, match=message):
            policies.make(spec, env)
    # a run trained on speed and turn only cannot be flown on climb
    run = tmp_path / "res_seed0"
    run.mkdir()
    shutil.copy(model, run / "model.zip")
    config = yaml.safe_load((model.parent / "train_config.yaml").read_text())
    (run / "train_config.yaml").write_text(yaml.safe_dump({**config, "residual_channels": ["speed", "turn"]}))
    with pytest.raises(controllers.ControllerError, match="never trained a residual on climb; allowed: a subset of speed, turn"):
        policies.make(f"residual:{run / 'model.zip'}[channels=turn+climb]", env)
    assert policies.make(f"residual:{run / 'model.zip'}[channels=turn]", env).mask.tolist() == [0.0, 1.0, 0.0]


def test_an_ensemble_flies_the_mean_of_its_members_clipped_actions(tmp_path):
    """``residual:A[ensemble=B+C]``: the residual output is the mean of the members' clipped mean
    actions, combined with the base as one run's; with itself as the only other member it is that
    run; a member trained otherwise, a missing file and a sampled flight are refused by name."""
    pytest.importorskip("stable_baselines3")
    import torch
    from stable_baselines3 import PPO

    model = Path(__file__).resolve().parent.parent / "baselines" / "rl" / "residual_swarm_mc5km_seed0" / "model.zip"
    config = yaml.safe_load((model.parent / "train_config.yaml").read_text())
    env = apf_marl.parallel_env("monte_carlo_5km_swarm")
    obs, _ = env.reset(seed=evaluation.SPLITS["development"])
    agents = list(env.agents)
    batch = np.stack([obs[a] for a in agents])

    def member(name, shift, **changes):
        run = tmp_path / name
        run.mkdir()
        ppo = PPO.load(str(model), device="cpu")
        with torch.no_grad():
            ppo.policy.action_net.bias += shift  # another seed's weights, as far as the ensemble can tell
        ppo.save(str(run / "model.zip"))
        (run / "train_config.yaml").write_text(yaml.safe_dump({**config, "seed": 7, **changes}))
        return run / "model.zip"

    other = member("other_seed7", 0.8)
    single = policies.make(f"residual:{model}", env)
    itself = policies.make(f"residual:{model}[ensemble={model}]", env)
    pair = policies.make(f"residual:{model}[ensemble={other}]", env)
    np.testing.assert_array_equal(itself.act_batch(batch, agents)[:, :3], single.act_batch(batch, agents)[:, :3])
    base, mine = policies.make(f"residual:{model}", env).outputs(batch, agents)  # each a first step
    _, theirs = policies.make(f"residual:{other}", env).outputs(batch, agents)
    _, mean = pair.outputs(batch, agents)
    assert (theirs == 1.0).any() and not np.array_equal(mine, theirs)  # the shift clips some slots
    np.testing.assert_allclose(mean, (mine + theirs) / 2, rtol=0, atol=1e-6)
    fresh = policies.make(f"residual:{model}[ensemble={other}]", env)  # its first step, as base's
    np.testing.assert_allclose(fresh.act_batch(batch, agents)[:, :3], single.combine(batch, base, mean)[:, :3],
                               rtol=0, atol=1e-6)  # the command slots (the others carry the base's messages)
    assert pair.name == f"residual:{model}[ensemble={other}]" and len(pair.members) == 2
    assert controllers.display_name(f"residual:{model}[channels=speed,ensemble={other}]").startswith(
        "residual:residual_swarm_mc5km_seed0[channels=speed,ensemble=")
    bolder = member("bolder_seed8", 0.0, alpha=0.5)
    for spec, message in [(f"residual:{model}[ensemble={bolder}]", "differs in alpha; an ensemble's members may differ in seed and training, not in how they fly"),
                          (f"residual:{model}[ensemble={tmp_path / 'none.zip'}]", "no model file"),
                          (f"residual:{model}[ensemble=]", "ensemble= needs model.zip paths")]:
        with pytest.raises(controllers.ControllerError, match=message):
            policies.make(spec, env)
    with pytest.raises(controllers.ControllerError, match="deterministic=false is not available for an ensemble"):
        policies.make(f"residual:{model}[ensemble={other},deterministic=false]", env)


def test_the_rl_report_gathers_the_swarm_residual_recipes_seed_by_seed(tmp_path):
    """``swarm_residual_recipes``: each recipe's seeds' safe successes (flight options kept apart),
    the base controller's count; folders flown on other fields, or a base that differs, are refused."""
    from apf_marl import rl_report

    flown = evaluation.evaluate(["t_apf"], "monte_carlo_5km", 2, seed=1, max_steps=40)
    rl = tmp_path / "rl"

    def folder(name, specs, safe, fields=2):
        rows = [{**r, "controller": c, "safe_success": bool(k < safe[c])} for c in specs
                for k, r in enumerate(flown[:fields])]
        (rl / name).mkdir(parents=True)
        evaluation.write_episodes(rl / name / "episodes.csv", rows)

    res = [f"residual:{rl}/res_seed{k}/model.zip" for k in range(2)]
    folder("a_dev", ["negotiated_apf", *res], {"negotiated_apf": 1, res[0]: 2, res[1]: 0})
    folder("b_dev", ["negotiated_apf", *(f"{c}[channels=speed+turn]" for c in res)],
           {"negotiated_apf": 1, f"{res[0]}[channels=speed+turn]": 1, f"{res[1]}[channels=speed+turn]": 2})
    recipes, reference, fields = rl_report.swarm_residual_recipes(rl, ("a_dev", "b_dev", "missing_dev"))
    assert recipes == {"res": [2, 0], "res[channels=speed+turn]": [1, 2]} and reference == 1 and fields == 2
    folder("c_dev", ["negotiated_apf"], {"negotiated_apf": 1}, fields=1)
    with pytest.raises(ValueError, match="1 fields, not the 2 fields of the other recipe folders"):
        rl_report.swarm_residual_recipes(rl, ("a_dev", "c_dev"))
    folder("d_dev", ["negotiated_apf"], {"negotiated_apf": 2})
    with pytest.raises(ValueError, match="negotiated_apf has 2 safe successes here, 1 elsewhere"):
        rl_report.swarm_residual_recipes(rl, ("a_dev", "d_dev"))


def test_a_run_records_its_policy_inputs_and_a_flight_is_checked_against_them(tmp_path):
    """``train`` writes ``policy_inputs.json``; a flight with fewer neighbor slots pads them as
    empty ones (the features the run trained on), one with other obstacle slots or more neighbor
    slots is refused by name, and a run without the file still flies (its slots inferred)."""
    spec = scenario(name="three_crossing", max_steps=60,
                    agents=[{"start": [-100.0, 0.0, 100.0], "goal": [100.0, 0.0, 100.0]},
                            {"start": [0.0, -100.0, 100.0], "goal": [0.0, 100.0, 100.0]},
                            {"start": [0.0, 100.0, 100.0], "goal": [0.0, -100.0, 100.0]}],
                    observation={"neighbors": 4})
    path = write_scenario(tmp_path, spec)
    model = train(TrainConfig(scenario=path, timesteps=256, n_envs=1, n_steps=128, batch_size=128, n_epochs=1,
                              bounds_features=True), tmp_path / "run", progress=False)
    record = json.loads((tmp_path / "run" / "policy_inputs.json").read_text())
    env = apf_marl.parallel_env(path)
    assert record["neighbor_slots"] == 4 and record["obstacle_slots"] == env.layout.n_obstacles
    narrow = apf_marl.parallel_env(path, observation={"neighbors": 2})
    policy = policies.make(f"ppo:{model}", narrow)
    assert policy.features.n_neighbors == 4 and policy.features.size == record["size"]
    obs, _ = narrow.reset(seed=1)
    assert set(policy.act(obs)) == set(narrow.agents)
    with pytest.raises(controllers.ControllerError, match="trained with 4 neighbor slots, this scenario observes 5"):
        policies.make(f"ppo:{model}", apf_marl.parallel_env(path, observation={"neighbors": 5}))
    (tmp_path / "run" / "policy_inputs.json").write_text(json.dumps({**record, "obstacle_slots": 99}))
    with pytest.raises(controllers.ControllerError, match="trained with 99 obstacle slots"):
        policies.make(f"ppo:{model}", narrow)
    (tmp_path / "run" / "policy_inputs.json").unlink()  # a run trained before the file: inferred
    assert policies.make(f"ppo:{model}", narrow).features.n_neighbors == 4


def test_the_bound_loss_charges_the_mean_action_beyond_its_soft_bound_and_keeps_the_entropy_bonus():
    """:class:`BoundedMeanPolicy` returns ``ent_coef·H − bound_loss·Σ max(0, |μ| − 1.1)²`` as its
    entropy, so SB3's PPO loss (at ``ent_coef`` 1) gains the bound loss: its gradient on the
    action net's bias is 2·bound_loss·mean(μ − 1.1) for a channel above the bound, 0 inside it."""
    import torch
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    from apf_marl.training.bound_loss import SOFT_BOUND, BoundedMeanPolicy

    obs_space, act_space = spaces.Box(-1, 1, (4,)), spaces.Box(-1, 1, (3,))
    bounded = BoundedMeanPolicy(obs_space, act_space, lambda _: 1e-3, entropy_weight=0.01, bound_weight=2.0)
    plain = ActorCriticPolicy(obs_space, act_space, lambda _: 1e-3)
    plain.load_state_dict(bounded.state_dict())  # the same parameters: flying is unchanged
    with torch.no_grad():
        bounded.action_net.bias.copy_(torch.tensor([3.0, 0.0, -2.5]))
        plain.action_net.bias.copy_(torch.tensor([3.0, 0.0, -2.5]))
    obs = torch.as_tensor(np.random.default_rng(0).uniform(-1, 1, (64, 4)), dtype=torch.float32)
    actions = torch.zeros((64, 3))
    values, log_prob, entropy = bounded.evaluate_actions(obs, actions)
    v0, lp0, h0 = plain.evaluate_actions(obs, actions)
    mean = plain.get_distribution(obs).distribution.mean.detach()
    excess = (torch.relu(mean - SOFT_BOUND) ** 2 + torch.relu(-SOFT_BOUND - mean) ** 2).sum(dim=1)
    assert torch.equal(values, v0) and torch.equal(log_prob, lp0)
    assert torch.allclose(entropy, 0.01 * h0 - 2.0 * excess)
    (-entropy.mean()).backward()  # SB3's entropy loss at ent_coef 1
    grad = bounded.action_net.bias.grad
    expect_high = 2 * 2.0 * (mean[:, 0] - SOFT_BOUND).clamp(min=0).mean()
    expect_low = -2 * 2.0 * (-SOFT_BOUND - mean[:, 2]).clamp(min=0).mean()
    assert torch.isclose(grad[0], expect_high) and torch.isclose(grad[2], expect_low)
    assert abs(float(grad[1])) < 1e-9  # a mean inside the soft bound is not charged (and H has no μ)


def test_a_run_with_a_bound_loss_trains_from_plain_weights_saves_and_flies(tmp_path):
    """``bound_loss`` trains with :class:`BoundedMeanPolicy` and PPO's ``ent_coef`` at 1 (the run's
    own entropy weight moves into the policy), starts from a plain ``MlpPolicy`` run's weights, and
    the saved model flies through ``ppo:PATH``; a combination it cannot serve is refused by name."""
    from stable_baselines3 import PPO

    from apf_marl.training.bound_loss import BoundedMeanPolicy

    base = dict(scenario="single_uav_open", n_envs=1, n_steps=128, batch_size=64, n_epochs=1, checkpoint_every=512)
    first = train(TrainConfig(timesteps=128, **base), tmp_path / "a", progress=False)
    bounded = train(TrainConfig(timesteps=256, bound_loss=0.5, ent_coef=0.02, **base), tmp_path / "b",
                    progress=False, init_from=first)
    model = PPO.load(str(bounded))
    assert isinstance(model.policy, BoundedMeanPolicy) and model.ent_coef == 1.0
    assert (model.policy.entropy_weight, model.policy.bound_weight) == (0.02, 0.5)
    env = apf_marl.parallel_env("single_uav_open")
    ctrl = policies.make(f"ppo:{bounded}", env)
    obs, _ = env.reset(seed=3)
    act = ctrl.act(obs)
    assert set(act) == set(env.agents) and all(np.all(np.abs(a) <= 1) for a in act.values())
    with pytest.raises(ValueError, match="(?s)bound_loss.*applies to algo ppo only"):
        TrainConfig(algo="recurrent_ppo", bound_loss=0.1)
    with pytest.raises(ValueError, match="(?s)critic.*not available with bound_loss"):
        TrainConfig(bound_loss=0.1, critic="centralised")


def test_a_policys_mean_actions_are_what_its_flown_command_clips():
    """``LearnedPolicy.mean_actions`` (``examples/speed_channel.py``) returns the action net's output
    unclipped: the shipped ninth-stage model's speed channel sits beyond +1 at the start of a
    field, and the command it flies is that mean clipped to [−1, 1]."""
    pytest.importorskip("stable_baselines3")
    from apf_marl import policies

    env = apf_marl.parallel_env("monte_carlo_5km")
    model = Path(__file__).parents[1] / "baselines/rl/replication/ppo_mc5km_rays_geodesic_stage9_more_seed4/model.zip"
    policy = policies.make(f"ppo:{model}", env)
    obs, _ = env.reset(seed=3)
    agents = list(env.agents)
    batch = np.stack([obs[a] for a in agents])
    mean = policy.mean_actions(policy.features(batch))[0]
    assert mean[:, 0].min() > 1.0
    np.testing.assert_array_equal(policy.act_batch(batch, agents)[:, :3], np.clip(mean, -1.0, 1.0))


def test_sampled_flight_draws_from_the_policys_gaussian_seeded_by_the_episode():
    """``ppo:PATH[deterministic=false]`` flies μ + σ·ε clipped to [−1, 1], with ε from the generator
    the controller's reset seeds: the same seed gives the same draws, another seed others, and an
    evaluation's rows repeat exactly; a bad value, an ensemble and a recurrent run are refused."""
    pytest.importorskip("stable_baselines3")
    from apf_marl import policies

    env = apf_marl.parallel_env("monte_carlo_5km")
    model = Path(__file__).parents[1] / "baselines/rl/replication/ppo_mc5km_rays_geodesic_stage9_more_seed4/model.zip"
    sampled = policies.make(f"ppo:{model}[deterministic=false]", env)
    assert sampled.name.endswith("[deterministic=false]") and not sampled.deterministic
    obs, _ = env.reset(seed=3)
    agents = list(env.agents)
    batch = np.stack([obs[a] for a in agents])
    mean = sampled.mean_actions(sampled.features(batch))[0]
    sigma = sampled.model.policy.log_std.detach().exp().numpy()

    def draw(seed: int) -> np.ndarray:
        sampled.reset(seed=seed)
        return sampled.act_batch(batch, agents)[:, :3]

    eps = np.random.default_rng(11).standard_normal(mean.shape)
    np.testing.assert_allclose(draw(11), np.clip(mean + sigma * eps, -1, 1), rtol=1e-6)
    np.testing.assert_array_equal(draw(11), draw(11))
    assert not np.array_equal(draw(11), draw(12))
    assert not np.array_equal(draw(11), policies.make(f"ppo:{model}", env).act_batch(batch, agents)[:, :3])
    spec = f"ppo:{model}[deterministic=false]"
    flown = [evaluation.evaluate([spec], "monte_carlo_5km", episodes=1, seed=0, max_steps=300)[0] for _ in range(2)]
    assert flown[0]["path_length"] == flown[1]["path_length"] and flown[0]["energy"] == flown[1]["energy"]
    for bad, message in [(f"ppo:{model}[deterministic=maybe]", "deterministic='maybe'; allowed: true"),
                         (f"ppo:{model}[deterministic=false,ensemble={model}]", "not available for an ensemble")]:
        with pytest.raises(controllers.ControllerError, match=message):
            policies.make(bad, env)
