"""Stable-Baselines3: score a scripted APF with SB3's evaluate_policy, then take a few PPO steps
on the swarm VecEnv (one slot per UAV).

    python examples/sb3_evaluate_apf.py         (needs the rl extra)
"""

import gymnasium
from stable_baselines3 import PPO
from stable_baselines3.common.evaluation import evaluate_policy

from apf_marl import controllers
from apf_marl.integrations.sb3 import vec_env

env = gymnasium.make("apf_marl/SingleUav-v0", scenario="single_uav_open")
mean, std = evaluate_policy(controllers.make("negotiated_apf", env), env, n_eval_episodes=2, warn=False)
print(f"negotiated_apf through evaluate_policy: return {mean:.1f} ± {std:.1f}")

venv = vec_env("ring_swap_6uav", n_envs=1, seed=0)
model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, device="cpu", seed=0).learn(384)
print(f"PPO: {model.num_timesteps} agent-steps on {venv.num_envs} slots")
