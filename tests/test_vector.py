"""apf_marl.vector_env: B worlds in one call, each bit-identical to a single env with its seed."""

from __future__ import annotations

import numpy as np
import pytest

import apf_marl
from apf_marl import _jit, controllers
from conftest import scenario


def lively(**patch):
    """Four UAVs crossing among moving cylinders, a 0.2 s link that loses 30 % of the packets,
    goals 150–400 m away and a 60-step limit: goals, failures and resets inside a 300-step window."""
    agents = [{"start": [-200.0, 0.0, 100.0], "goal": [200.0, 0.0, 100.0]},
              {"start": [0.0, -200.0, 100.0], "goal": [0.0, 200.0, 100.0]},
              {"start": [-100.0, -100.0, 100.0], "goal": [20.0, 120.0, 100.0]},
              {"start": [150.0, 150.0, 100.0], "goal": [-50.0, 20.0, 100.0]}]
    obstacles = [{"type": "cylinder", "center": [60.0, 30.0], "radius": 25.0, "height": [0.0, 300.0],
                  "velocity": [-3.0, 1.0, 0.0]},
                 {"type": "box", "center": [-60.0, -40.0, 100.0], "size": [30.0, 20.0, 200.0], "yaw": 0.4,
                  "velocity": [2.0, 2.0, 0.0]}]
    base = dict(agents=agents, obstacles=obstacles, max_steps=60, link={"delay": 0.2, "drop": 0.3, "message_size": 4},
                observation={"neighbors": 3, "obstacles": 2})
    base.update(patch)
    return scenario(**base)


def single_rollouts(spec, seeds, actions):
    """The reference: one parallel_env per seed, stepped with the same actions, reset (seed
    continued) whenever every agent has finished."""
    envs = [apf_marl.parallel_env(spec) for _ in seeds]
    for e, s in zip(envs, seeds):
        e.reset(seed=s)
    steps = []
    for t in range(actions.shape[0]):
        row = []
        for b, e in enumerate(envs):
            live = list(e.agents)
            obs, rew, term, trunc, _ = e.step({a: actions[t, b, e.possible_agents.index(a)] for a in live})
            row.append((obs, rew, term, trunc))
            if not e.agents:
                first, _ = e.reset()
                row[-1] += (first,)
        steps.append(row)
    return envs, steps


def compare(vec, spec, seeds, actions):
    obs, _ = vec.reset(seed=list(seeds))
    _, reference = single_rollouts(spec, seeds, actions)
    names = vec.possible_agents
    resets = ends = 0
    for t in range(actions.shape[0]):
        obs, rew, term, trunc, info = vec.step(actions[t])
        for b, ref in enumerate(reference[t]):
            s_obs, s_rew, s_term, s_trunc = ref[:4]
            seen = info["final_obs"][b] if info["_final_obs"][b] else obs[b]
            for i, a in enumerate(names):
                if a in s_obs:
                    assert np.array_equal(seen[i], s_obs[a]), (t, b, a)
                    assert rew[b, i] == s_rew[a] and term[b, i] == s_term[a] and trunc[b, i] == s_trunc[a], (t, b, a)
                    ends += bool(s_term[a])
                else:  # padding
                    assert not seen[i].any() and rew[b, i] == 0.0 and not term[b, i] and not trunc[b, i]
                    assert not info["alive"][b, i] or info["_final_obs"][b]
            assert info["_final_obs"][b] == (len(ref) == 5)
            if len(ref) == 5:
                resets += 1
                for i, a in enumerate(names):
                    assert np.array_equal(obs[b, i], ref[4][a])
    return resets, ends


@pytest.mark.parametrize("jit", [True, False])
def test_every_env_is_the_single_env_with_its_seed_bit_for_bit(jit, monkeypatch):
    """300 steps with delay, loss, moving obstacles, goals, collisions and resets inside the window,
    with the speed-dependent ``overspeed`` charge on; compiled (one call for every env) and numpy."""
    monkeypatch.setattr(_jit, "ENABLED", jit and _jit.AVAILABLE)
    spec = lively(rewards={"overspeed": -2.0})
    seeds = [3, 11, 12]
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (300, len(seeds), 4, 7)).astype(np.float32)
    actions[..., 0] = np.abs(actions[..., 0])  # mostly forward: goals are reached, obstacles hit
    vec = apf_marl.vector_env(spec, num_envs=len(seeds))
    resets, ends = compare(vec, spec, seeds, actions)
    assert resets >= 9 and ends >= 3
    assert all((s is not None) == jit for s in vec._slots)  # compiled: every world in the one call


def test_worlds_that_need_python_step_beside_compiled_ones():
    """Random-walking obstacles and gusts step in Python, bit-identical all the same."""
    spec = lively(wind={"velocity": [2.0, 0.0, 0.0], "gusts": {"rate": 0.2, "amplitude": 3.0}})
    vec = apf_marl.vector_env(spec, num_envs=2)
    actions = np.random.default_rng(1).uniform(-1, 1, (150, 2, 4, 7)).astype(np.float32)
    assert compare(vec, spec, [5, 6], actions)[0] >= 4
    assert all(s is None for s in vec._slots)  # the gusts keep every world in Python


def test_reset_seeds_give_the_generated_fields_of_the_single_env():
    vec = apf_marl.vector_env("monte_carlo_5km", num_envs=3)
    vec.reset(seed=40)
    for b in range(3):
        single = apf_marl.parallel_env("monte_carlo_5km")
        single.reset(seed=40 + b)
        assert [o.model_dump() for o in vec.envs[b].field_obstacles] == [o.model_dump() for o in single.field_obstacles]
    seeded = apf_marl.vector_env("monte_carlo_5km", num_envs=2, autoreset_seed=lambda b, k: 1000 * b + k)
    seeded.reset(seed=[7, 9])
    assert seeded.reset_seeds == [7, 9]


@pytest.mark.parametrize("name", ["t_apf", "negotiated_apf", "im_apf"])
def test_a_controller_over_the_batch_acts_as_one_controller_per_env(name):
    """300 steps with delay, loss, moving obstacles and resets inside the window: the batched
    controller's actions equal those of a controller per single env, bit for bit."""
    spec = lively(max_steps=90)
    seed_of = lambda b, k: 100 * b + k  # noqa: E731 (each env's k-th episode)
    vec = apf_marl.vector_env(spec, num_envs=3, autoreset_seed=seed_of)
    ctrl = controllers.make_vector(name, vec)
    obs, info = vec.reset(seed=[seed_of(b, 0) for b in range(3)])
    ctrl.reset(seeds=vec.reset_seeds)
    singles = [apf_marl.parallel_env(spec) for _ in range(3)]
    s_ctrl = [controllers.make(name, e) for e in singles]
    s_obs = []
    for b, (e, c) in enumerate(zip(singles, s_ctrl)):
        s_obs.append(e.reset(seed=seed_of(b, 0))[0])
        c.reset(seed=seed_of(b, 0))
    episodes = [0, 0, 0]
    for _ in range(300):
        actions = ctrl.act(obs, info["alive"])
        for b, (e, c) in enumerate(zip(singles, s_ctrl)):
            s_act = c.act(s_obs[b])
            assert all(np.array_equal(actions[b, vec.possible_agents.index(a)], s_act[a]) for a in s_act)
            s_obs[b] = e.step(s_act)[0]
            if not e.agents:
                episodes[b] += 1
                s_obs[b] = e.reset(seed=seed_of(b, episodes[b]))[0]
                c.reset(seed=seed_of(b, episodes[b]))
        obs, _, _, _, info = vec.step(actions)
        for b in np.flatnonzero(info["_final_obs"]).tolist():
            ctrl.reset(env=b, seeds=vec.reset_seeds[b])
    assert min(episodes) >= 2


def test_bad_actions_are_refused_by_shape_and_by_slot():
    vec = apf_marl.vector_env("crossing_3uav", num_envs=2)
    with pytest.raises(ValueError, match="before reset"):
        vec.step(np.zeros(vec.action_space.shape))
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"expected \(2, 3, 7\)"):
        vec.step(np.zeros((2, 3, 3)))
    bad = np.zeros(vec.action_space.shape)
    bad[1, 2, 0] = np.nan
    with pytest.raises(ValueError, match=r"\(1, 2\)"):
        vec.step(bad)
    with pytest.raises(ValueError, match="num_envs"):
        apf_marl.vector_env("crossing_3uav", num_envs=0)
    with pytest.raises(ValueError, match="one per env"):
        vec.reset(seed=[1])


def test_finished_slots_are_padding_until_their_env_resets():
    spec = scenario(agents=[{"start": [0.0, 0.0, 100.0], "goal": [30.0, 0.0, 100.0]},
                            {"start": [0.0, 300.0, 100.0], "goal": [900.0, 300.0, 100.0]}], max_steps=50)
    vec = apf_marl.vector_env(spec, num_envs=1)
    vec.reset(seed=0)
    forward = np.zeros(vec.action_space.shape)
    forward[..., 0] = 1.0
    seen_end = False
    for _ in range(49):
        obs, rew, term, trunc, info = vec.step(forward)
        if term[0, 0]:
            seen_end = True
            assert info["goal_reached"][0, 0] and not info["alive"][0, 0]
        elif seen_end:
            assert not obs[0, 0].any() and rew[0, 0] == 0.0 and not info["alive"][0, 0]
    assert seen_end
    obs, rew, term, trunc, info = vec.step(forward)  # step 50: the time limit ends uav_1, the env resets
    assert trunc[0, 1] and info["_final_obs"][0] and info["alive"].all()


@pytest.mark.parametrize("residual,gate,channels,charge,speed", [
    (None, None, None, 0.0, "additive"), ("negotiated_apf", None, None, 0.0, "additive"),
    ("negotiated_apf", (20.0, 150.0), None, 0.0, "relative"), ("negotiated_apf", None, ("speed", "turn"), -0.05, "additive")])
def test_the_sb3_vec_env_over_it_feeds_ppo_what_the_per_env_adapter_does(residual, gate, channels, charge, speed):
    """VectorSwarmVecEnv against SwarmVecEnv over ParallelEnvs (ResidualEnv-wrapped for residual
    RL, with and without the gate): the same observations, rewards, dones and terminal
    observations, slot for slot."""
    from apf_marl.training.residual import ResidualEnv
    from apf_marl.training.vec_env import SwarmVecEnv
    from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

    spec = lively(max_steps=70)

    def make():
        env = apf_marl.parallel_env(spec)
        return ResidualEnv(env, residual, gate=gate, channels=channels, charge=charge, speed=speed) if residual else env

    old = SwarmVecEnv([make] * 3, seed=5)
    new = VectorSwarmVecEnv(spec, num_envs=3, seed=5, residual=residual, gate=gate, residual_channels=channels,
                            residual_charge=charge, residual_speed=speed)
    assert new.observation_space == old.observation_space and new.num_envs == old.num_envs == 12
    o1, o2 = old.reset(), new.reset()
    assert np.array_equal(o1, o2)
    rng = np.random.default_rng(2)
    dones_seen = 0
    for _ in range(300):
        a = rng.uniform(-1, 1, (12, 3)).astype(np.float32)
        a[:, 0] = np.abs(a[:, 0])
        o1, r1, d1, i1 = old.step(a)
        o2, r2, d2, i2 = new.step(a)
        assert np.array_equal(o1, o2) and np.array_equal(r1, r2) and np.array_equal(d1, d2)
        for x, y in zip(i1, i2):
            assert ("terminal_observation" in x) == ("terminal_observation" in y)
            if "terminal_observation" in x:
                assert np.array_equal(x["terminal_observation"], y["terminal_observation"])
                assert x["TimeLimit.truncated"] == y["TimeLimit.truncated"]
            assert x.get("padding", False) == y.get("padding", False)
        dones_seen += int(d1.sum())
    assert dones_seen >= 20


def test_mask_padding_leaves_the_padding_slots_out_of_both_losses():
    """``mask_padding`` on a swarm rollout in which UAVs end before their world resets: the padding
    samples (told by the step's ``info["padding"]``) get advantage 0 and return = value, the real
    ones advantages normalised over the rollout; the numpy rule alone does the same."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback

    from apf_marl.training.padding_mask import mask_padding, padding_mask_callback
    from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

    adv, ret, val = np.arange(6.0).reshape(3, 2), np.ones((3, 2)), np.full((3, 2), 7.0)
    pad = np.array([[False, True], [False, False], [True, False]])
    mask_padding(adv, ret, val, pad)
    assert adv[pad].tolist() == [0.0, 0.0] and ret[pad].tolist() == [7.0, 7.0] and ret[~pad].tolist() == [1.0] * 4
    assert adv[~pad].mean() == pytest.approx(0.0) and adv[~pad].std() == pytest.approx(1.0, rel=1e-6)

    seen = {}

    class Look(BaseCallback):
        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            buffer = self.model.rollout_buffer
            pad = self.model_callback.padding
            seen.update(fraction=pad.mean(), adv=buffer.advantages[pad].copy(), real=buffer.advantages[~pad].copy(),
                        gap=(buffer.returns - buffer.values)[pad].copy())

    agents = [{"start": [-200.0, 0.0, 100.0], "goal": [-160.0, 0.0, 100.0]},  # home within the limit
              {"start": [0.0, -200.0, 100.0], "goal": [0.0, 200.0, 100.0]}]
    vec = VectorSwarmVecEnv(lively(max_steps=60, agents=agents), num_envs=2, seed=3)
    model = PPO("MlpPolicy", vec, n_steps=300, batch_size=300, n_epochs=1, normalize_advantage=False, seed=0,
                device="cpu")
    mask = padding_mask_callback()
    look = Look()
    look.model_callback = mask
    model.learn(total_timesteps=300 * vec.num_envs, callback=[mask, look])
    assert 0.0 < seen["fraction"] < 1.0  # padding happened, and not only padding
    assert not seen["adv"].any() and not seen["gap"].any()
    assert seen["real"].mean() == pytest.approx(0.0, abs=1e-5) and seen["real"].std() == pytest.approx(1.0, rel=1e-4)
    from apf_marl.training.config import TrainConfig

    with pytest.raises(ValueError, match="(?s)mask_padding.*applies to algo ppo only"):
        TrainConfig(algo="recurrent_ppo", mask_padding=True)
