"""PettingZoo API compliance and the env contract beyond what the stock checkers test."""

from __future__ import annotations

import copy
import pickle
import random
import warnings

import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, render_test
from pettingzoo.utils.conversions import parallel_to_aec

import apf_marl
from apf_marl import controllers, scenarios
from apf_marl.environment.parallel import EVENT_CODES
from conftest import constant_action, scenario

LOSSY = {"delay": 0.25, "drop": 0.3}


def random_actions(env, rng):
    return {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}


@pytest.mark.parametrize("name", scenarios.names())
def test_parallel_api(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(apf_marl.parallel_env(name, max_steps=300), num_cycles=300)


@pytest.mark.parametrize("name", scenarios.names())
def test_aec_api(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        api_test(apf_marl.env(name, max_steps=200), num_cycles=200)


def test_parallel_env_is_native():
    from pettingzoo import ParallelEnv

    env = apf_marl.parallel_env()
    assert isinstance(env, ParallelEnv) and type(env).__name__ == "UavSwarmEnv"


def rollout(env, seed, steps, action_seed=0):
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    trace = [obs]
    for _ in range(steps):
        if not env.agents:
            obs, _ = env.reset()
            trace.append(obs)
            continue
        out = env.step(random_actions(env, rng))
        trace.append(out)
    return trace


def assert_same(a, b):
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            assert_same(a[k], b[k])
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            assert_same(x, y)
    elif isinstance(a, np.ndarray):
        np.testing.assert_array_equal(a, b)
    else:
        assert a == b or (a != a and b != b)


@pytest.mark.parametrize("name", ["crossing_3uav", "monte_carlo_5km"])
def test_two_envs_same_seed_are_identical_for_500_steps(name):
    a = rollout(apf_marl.parallel_env(name, link=LOSSY, max_steps=120), 7, 500)
    b = rollout(apf_marl.parallel_env(name, link=LOSSY, max_steps=120), 7, 500)
    assert_same(a, b)


def test_different_seeds_give_different_fields_and_loss_patterns():
    env = apf_marl.parallel_env("monte_carlo_5km")
    env.reset(seed=1)
    f1 = env.field_obstacles
    env.reset(seed=2)
    assert env.field_obstacles != f1
    losses = []
    for seed in (1, 2):
        env = apf_marl.parallel_env("crossing_3uav", link={"drop": 0.5})
        env.reset(seed=seed)
        ages = []
        for _ in range(60):
            obs, *_ = env.step({a: constant_action(env, a, v=0.0) for a in env.agents})
            ages.append([env.decode(obs[a])["neighbors"]["age"].tolist() for a in obs])
        losses.append(ages)
    assert losses[0] != losses[1]


@pytest.mark.parametrize("name", ["crossing_3uav", "u_trap", "monte_carlo_5km"])
def test_observations_in_space_float32_finite_20_seeds_x_1000_steps(name):
    env = apf_marl.parallel_env(name, link=LOSSY, max_steps=250)
    rng = np.random.default_rng(0)
    for seed in range(20):
        obs, infos = env.reset(seed=seed)
        steps = 0
        while steps < 1000:
            if not env.agents:
                obs, infos = env.reset()
            for a, o in obs.items():
                assert o.dtype == np.float32 and np.all(np.isfinite(o))
                assert env.observation_space(a).contains(o), a
            obs, rew, term, trunc, infos = env.step(random_actions(env, rng))
            steps += 1
            for a in obs:
                assert type(rew[a]) is float and np.isfinite(rew[a])
                assert type(term[a]) is bool and type(trunc[a]) is bool
                assert isinstance(infos[a], dict)
            assert obs.keys() == rew.keys() == term.keys() == trunc.keys() == infos.keys()


def test_crashed_uav_is_terminated_once_then_gone():
    agents = [{"start": [-100.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0]},
              {"start": [100.0, 0.0, 100.0], "goal": [-900.0, 0.0, 100.0]},
              {"start": [0.0, 500.0, 100.0], "goal": [0.0, -900.0, 100.0]}]
    env = apf_marl.parallel_env(scenario(agents=agents))
    env.reset(seed=0)
    seen = {a: 0 for a in env.possible_agents}
    for _ in range(100):
        _, _, term, trunc, infos = env.step({a: constant_action(env, a, v=0.0) for a in env.agents})
        for a, t in term.items():
            seen[a] += t
            if t:
                assert not trunc[a] and infos[a]["event"] == "uav"
                assert a not in env.agents
    assert seen == {"uav_0": 1, "uav_1": 1, "uav_2": 0}
    assert env.agents == ["uav_2"]


def test_truncation_comes_exactly_at_max_steps():
    env = apf_marl.parallel_env("crossing_3uav", max_steps=37)
    env.reset(seed=0)
    for k in range(1, 38):
        _, _, term, trunc, _ = env.step({a: constant_action(env, a, v=-1.0) for a in env.agents})
        assert not any(term.values())
        assert all(trunc.values()) == (k == 37) and any(trunc.values()) == (k == 37)
    assert env.agents == []
    with pytest.raises(ValueError, match="every agent finished"):
        env.step({})


def test_reset_after_long_episode_equals_fresh_env():
    env = apf_marl.parallel_env("crossing_3uav", link=LOSSY)
    rollout(env, 3, 400)
    a = rollout(env, 11, 50)
    b = rollout(apf_marl.parallel_env("crossing_3uav", link=LOSSY), 11, 50)
    assert_same(a, b)


def test_global_random_state_changes_nothing():
    def run(disturb):
        env = apf_marl.parallel_env("crossing_3uav", link=LOSSY)
        rng = np.random.default_rng(0)
        obs, _ = env.reset(seed=4)
        out = []
        for _ in range(100):
            if disturb:
                np.random.seed(123)  # noqa: NPY002 - the legacy global state is what this test disturbs
                np.random.random(10)  # noqa: NPY002
                random.random()
            out.append(env.step(random_actions(env, rng)))
        return out

    assert_same(run(False), run(True))


def test_observations_and_infos_share_no_memory():
    env = apf_marl.parallel_env("crossing_3uav")
    obs1, _ = env.reset(seed=0)
    keep = {a: o.copy() for a, o in obs1.items()}
    obs2, _, _, _, info2 = env.step({a: constant_action(env, a) for a in env.agents})
    obs3, _, _, _, info3 = env.step({a: constant_action(env, a) for a in env.agents})
    for a in obs1:
        np.testing.assert_array_equal(obs1[a], keep[a])
        assert not np.shares_memory(obs2[a], obs3[a])
        assert info2[a] is not info3[a]


def test_pickle_and_deepcopy_mid_episode_continue_identically():
    env = apf_marl.parallel_env("crossing_3uav", link=LOSSY)
    rng = np.random.default_rng(0)
    env.reset(seed=2)
    for _ in range(30):
        env.step(random_actions(env, rng))
    twins = [pickle.loads(pickle.dumps(env)), copy.deepcopy(env)]
    acts = [random_actions(env, np.random.default_rng(k)) for k in range(50)]
    ref = [env.step(a) for a in acts]
    for twin in twins:
        assert_same(ref, [twin.step(a) for a in acts])


def test_render_rgb_array_and_close_twice():
    env = apf_marl.parallel_env("u_trap", render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(5):
        env.step({a: constant_action(env, a) for a in env.agents})
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 0
    env.close()
    env.close()


def test_render_test_through_aec():
    render_test(lambda render_mode=None: parallel_to_aec(apf_marl.parallel_env("crossing_3uav", render_mode=render_mode, max_steps=20)))


def test_unknown_render_mode_is_refused():
    with pytest.raises(ValueError, match="render_mode 'video' is not supported; allowed: None, 'human', 'rgb_array'"):
        apf_marl.parallel_env(render_mode="video")


@pytest.mark.parametrize("seed", [-1, 1.5, True, "3"])
def test_bad_seed_is_refused(seed):
    with pytest.raises(ValueError, match="seed must be a non-negative int"):
        apf_marl.parallel_env().reset(seed=seed)


def test_step_before_reset_is_refused():
    with pytest.raises(ValueError, match="before reset"):
        apf_marl.parallel_env().step({"uav_0": np.zeros(7)})


@pytest.mark.parametrize("bad, match", [
    (lambda env: {**{a: np.zeros(7) for a in env.agents}, "uav_9": np.zeros(7)}, r"unknown or finished agents \['uav_9'\]"),
    (lambda env: {a: np.zeros(5) for a in env.agents}, r"shape \(5,\); expected \(7,\)"),
    (lambda env: {a: np.full(7, np.nan) for a in env.agents}, "contain NaN or inf"),
    (lambda env: {a: np.zeros(7) for a in env.agents[:2]}, r"no action for live agents \['uav_2'\]"),
    (lambda env: {a: "fast" for a in env.agents}, "shape"),
])
def test_bad_actions_are_refused(bad, match):
    env = apf_marl.parallel_env()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        env.step(bad(env))


TWO_AGENTS = [{"start": [0.0, 0.0, 100.0], "goal": [11.0, 0.0, 100.0]},
              {"start": [0.0, 300.0, 100.0], "goal": [900.0, 300.0, 100.0]}]


def test_actions_for_finished_agents_are_ignored_unless_strict():
    """As stock PettingZoo envs (TorchRL sends an action for every agent): a finished agent's
    action changes nothing; ``strict_actions=True`` refuses it; an unknown name always raises."""
    runs = []
    for give_finished in (False, True):
        env = apf_marl.parallel_env(scenario(agents=TWO_AGENTS))
        env.reset(seed=0)
        _, _, term, _, infos = env.step({a: constant_action(env, a) for a in env.agents})
        assert term["uav_0"] and infos["uav_0"]["event"] == "goal" and env.agents == ["uav_1"]
        agents = env.possible_agents if give_finished else env.agents
        obs, *_ = env.step({a: constant_action(env, a, w=0.3) for a in agents})
        assert list(obs) == ["uav_1"]
        runs.append(obs["uav_1"])
    np.testing.assert_array_equal(runs[0], runs[1])
    strict = apf_marl.parallel_env(scenario(agents=TWO_AGENTS), strict_actions=True)
    strict.reset(seed=0)
    strict.step({a: constant_action(strict, a) for a in strict.agents})
    with pytest.raises(ValueError, match=r"unknown or finished agents \['uav_0'\]"):
        strict.step({a: constant_action(strict, a) for a in strict.possible_agents})


def test_an_agent_ending_at_the_time_limit_is_truncated_too():
    """RLlib ends an episode when all agents are terminated or all truncated: an agent that
    reaches its goal on the last step is terminated and truncated, so the episode ends."""
    env = apf_marl.parallel_env(scenario(agents=TWO_AGENTS), max_steps=1)
    env.reset(seed=0)
    _, _, term, trunc, _ = env.step({a: constant_action(env, a) for a in env.agents})
    assert term == {"uav_0": True, "uav_1": False} and trunc == {"uav_0": True, "uav_1": True}
    assert env.agents == []


def test_reset_infos_have_the_step_infos_keys_and_numeric_codes():
    env = apf_marl.parallel_env(scenario(agents=TWO_AGENTS))
    _, reset_infos = env.reset(seed=0)
    _, _, _, _, infos = env.step({a: constant_action(env, a) for a in env.agents})
    for a in env.possible_agents:
        assert reset_infos[a].keys() == infos[a].keys()
        assert reset_infos[a]["event_code"] == 0 and reset_infos[a]["collided_with_id"] == -1
        assert reset_infos[a]["min_separation"] == pytest.approx(300.0)
    assert infos["uav_0"]["event"] == "goal" and infos["uav_0"]["event_code"] == EVENT_CODES["goal"]
    assert all(isinstance(v, (bool, int, float)) for k, v in infos["uav_1"].items() if k not in ("event", "collided_with"))


def test_max_cycles_is_max_steps():
    """PettingZoo's name (its max_cycles_test, BenchMARL's max_steps) for the time limit."""
    from pettingzoo.test import max_cycles_test

    assert apf_marl.parallel_env("ring_swap_6uav", max_cycles=10).scenario.max_steps == 10
    with pytest.raises(ValueError, match="disagree"):
        apf_marl.parallel_env(max_cycles=10, max_steps=20)
    max_cycles_test(apf_marl)


def test_env_pickles_and_copies_after_render():
    pytest.importorskip("matplotlib")
    env = apf_marl.parallel_env("crossing_3uav", render_mode="rgb_array")
    env.reset(seed=0)
    env.render()
    for clone in (pickle.loads(pickle.dumps(env)), copy.deepcopy(env)):
        assert clone.agents == env.agents and clone.render().shape == env.render().shape


def test_controllers_fly_the_gymnasium_env_through_sb3_evaluate_policy():
    gym = pytest.importorskip("gymnasium")
    evaluation = pytest.importorskip("stable_baselines3.common.evaluation")
    env = gym.make("apf_marl/SingleUav-v0", scenario="single_uav_open")
    ctrl = controllers.make("negotiated_apf", env)
    rewards, _ = evaluation.evaluate_policy(ctrl, env, n_eval_episodes=1, warn=False, return_episode_rewards=True)
    assert rewards[0] > 50.0  # reaches the goal (goal bonus 100)
    with pytest.raises(ValueError, match="needs an apf_marl env"):
        controllers.make("t_apf", gym.make("CartPole-v1"))


def test_decode_names_every_slot():
    env = apf_marl.parallel_env("u_trap", uav={"sensing_range": 1000.0})
    obs, _ = env.reset(seed=0)
    f = env.decode(obs["uav_0"])
    np.testing.assert_allclose(f["position"], [-600.0, 0.0, 100.0])
    np.testing.assert_allclose(f["goal_vector"], [1200.0, 0.0, 0.0])
    assert f["obstacles"]["valid"][0] and f["obstacles"]["type"][0] == 2
    np.testing.assert_allclose(f["obstacles"]["rel_center"][0], [600.0, 0.0, 50.0])
    np.testing.assert_allclose(f["obstacles"]["size"][0], [300.0, 400.0, 300.0])
    assert f["obstacles"]["clearance"][0] == pytest.approx(np.hypot(450.0, 180.0), abs=1e-3)  # arm tip
    assert not f["obstacles"]["valid"][1:].any() and not f["neighbors"]["valid"].any()
    assert len(env.layout.slot_names()) == env.observation_space("uav_0").shape[0]


def test_rewards_follow_the_weights():
    env = apf_marl.parallel_env(scenario(rewards={"progress": 2.0, "control": 0.0}))
    env.reset(seed=0)
    _, rew, *_ = env.step({"uav_0": constant_action(env, "uav_0", v=1.0)})
    assert rew["uav_0"] == pytest.approx(2.0)  # full speed straight at the goal: progress 1


@pytest.mark.parametrize("jit", [True, False])
def test_the_clearance_weight_charges_each_step_closer_than_l_safe_to_an_obstacle(monkeypatch, jit):
    """A UAV flying along a wall 8 m away (L_safe 10 m) pays ``clearance`` every step, one 12 m
    away never does; the weight is off by default."""
    from apf_marl import _jit

    monkeypatch.setattr(_jit, "ENABLED", jit and _jit.ENABLED)
    wall = {"type": "box", "center": [0.0, 9.0, 100.0], "size": [800.0, 2.0, 200.0], "yaw": 0.0}
    paid = []
    for offset, weight in ((0.0, -3.0), (-4.0, -3.0), (0.0, 0.0)):  # wall surface 8 m, 12 m, 8 m away
        moved = dict(wall, center=[0.0, 9.0 - offset, 100.0])
        env = apf_marl.parallel_env(scenario(obstacles=[moved], rewards={"progress": 0.0, "control": 0.0,
                                                                         "clearance": weight}))
        env.reset(seed=0)
        _, rew, *_ = env.step({"uav_0": constant_action(env, "uav_0", v=1.0)})
        paid.append(rew["uav_0"])
    assert paid == [-3.0, 0.0, 0.0]


@pytest.mark.parametrize("jit", [True, False])
def test_the_time_weight_charges_every_step_of_a_uav_still_flying(monkeypatch, jit):
    """``time`` is paid each step whatever the UAV does, hovering included, by the env and the
    vector env alike; off by default."""
    from apf_marl import _jit

    monkeypatch.setattr(_jit, "ENABLED", jit and _jit.ENABLED)
    quiet = {"progress": 0.0, "control": 0.0}
    for weight, expected in ((-0.25, -0.25), (0.0, 0.0)):
        env = apf_marl.parallel_env(scenario(rewards=dict(quiet, time=weight)))
        env.reset(seed=0)
        for v in (1.0, 0.0, -1.0):
            _, rew, *_ = env.step({"uav_0": constant_action(env, "uav_0", v=v)})
            assert rew["uav_0"] == pytest.approx(expected)
    assert apf_marl.parallel_env(scenario()).scenario.rewards.time == 0.0
    vec = apf_marl.vector_env(scenario(rewards=dict(quiet, time=-0.25)), num_envs=2)
    vec.reset(seed=0)
    for _ in range(3):
        assert vec.step(np.zeros(vec.action_space.shape))[1].tolist() == [[-0.25]] * 2


@pytest.mark.parametrize("jit", [True, False])
def test_the_heading_weight_charges_each_radian_turned(monkeypatch, jit):
    """``heading`` is paid per radian of heading change over the step, left and right turns
    alike and nothing flying straight, by the env and the vector env alike; off by default."""
    from apf_marl import _jit

    monkeypatch.setattr(_jit, "ENABLED", jit and _jit.ENABLED)
    quiet = {"progress": 0.0, "control": 0.0}
    for turn in (1.0, -0.5, 0.0):
        env = apf_marl.parallel_env(scenario(rewards=dict(quiet, heading=-2.0)))
        env.reset(seed=0)
        for _ in range(3):
            before = env.world.heading[0]
            _, rew, *_ = env.step({"uav_0": constant_action(env, "uav_0", v=1.0, w=turn)})
            turned = abs((env.world.heading[0] - before + np.pi) % (2 * np.pi) - np.pi)
            assert rew["uav_0"] == pytest.approx(-2.0 * turned, abs=1e-12)
            assert (turned > 0) == (turn != 0.0)
    assert apf_marl.parallel_env(scenario()).scenario.rewards.heading == 0.0
    vec = apf_marl.vector_env(scenario(rewards=dict(quiet, heading=-2.0)), num_envs=2)
    vec.reset(seed=0)
    action = np.zeros(vec.action_space.shape)
    action[..., :3] = (1.0, 1.0, 0.0)
    for _ in range(3):
        rewards = vec.step(action)[1]
        assert (rewards < 0).all() and rewards[0, 0] == pytest.approx(rewards[1, 0])


@pytest.mark.parametrize("name", ["crossing_3uav", "ring_swap_6uav", "complex_u_clutter", "monte_carlo_5km_swarm"])
def test_observations_stay_inside_finite_bounds(name):
    """Every bound is finite (SuperSuit's normalize_obs and the checkers need it) and random
    flying with wind and moving obstacles keeps every observation inside its space."""
    env = apf_marl.parallel_env(name, wind={"velocity": [6.0, -4.0, 0.5]}, max_steps=400)
    space = env.observation_space(env.possible_agents[0])
    assert np.isfinite(space.low).all() and np.isfinite(space.high).all() and (space.low < space.high).all()
    rng = np.random.default_rng(0)
    for seed in (0, 1):
        obs, _ = env.reset(seed=seed)
        for _ in range(400):
            assert all(space.contains(o) for o in obs.values())
            if not env.agents:
                break
            obs, *_ = env.step({a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents})


def test_observations_outside_the_bounds_are_clipped():
    """A pathological obstacle (larger than twice the field's diagonal) is clipped into the space."""
    spec = scenario(obstacles=[{"type": "box", "center": [500.0, 500.0, 100.0], "size": [9000.0, 10.0, 10.0],
                                "yaw": 0.0}], uav={"sensing_range": 20000.0})
    env = apf_marl.parallel_env(spec)
    obs, _ = env.reset(seed=0)
    space = env.observation_space("uav_0")
    assert space.contains(obs["uav_0"])
    assert env.decode(obs["uav_0"])["obstacles"]["size"][0, 0] == space.high[env.layout.obstacle_slice][6]


def test_supersuit_normalize_obs_runs_over_the_finite_bounds():
    ss = pytest.importorskip("supersuit")
    env = ss.normalize_obs_v0(apf_marl.parallel_env("ring_swap_6uav"))
    obs, _ = env.reset(seed=0)
    for _ in range(20):
        assert all(np.isfinite(o).all() and o.min() >= 0.0 and o.max() <= 1.0 for o in obs.values())
        obs, *_ = env.step({a: np.zeros(env.action_space(a).shape, dtype=np.float32) for a in env.agents})


@pytest.mark.parametrize("name", ["crossing_3uav", "complex_u_clutter", "monte_carlo_5km_v2", "monte_carlo_5km_swarm"])
def test_global_state_is_fixed_size_inside_its_space_and_decodes(name):
    """``state()`` for centralised critics: every UAV and obstacle, ended UAVs zeroed, the generated
    fields' obstacles within the generator's ``max_obstacles``, always inside ``state_space``."""
    env = apf_marl.parallel_env(name, max_steps=200)
    space = env.state_space
    assert np.isfinite(space.low).all() and np.isfinite(space.high).all()
    rng = np.random.default_rng(0)
    for seed in range(4):
        env.reset(seed=seed)
        state = env.state()
        assert state.shape == space.shape and space.contains(state)
        named = env.decode_state(state)
        np.testing.assert_allclose(named["position"], env.world.position, rtol=1e-6)
        assert named["obstacles"]["valid"].sum() == env.world.obstacles.n
        while env.agents:
            env.step({a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents})
            state = env.state()
            assert space.contains(state)
            named = env.decode_state(state)
            assert (named["active"] == env.world.active).all()
            assert not named["position"][~env.world.active].any()
