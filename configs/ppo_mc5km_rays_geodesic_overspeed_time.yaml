# The overspeed recipe with a cost of time: ppo_mc5km_rays_geodesic_overspeed (same training
# fields, inputs, network, PPO settings, 2 M agent-steps, rewards.overspeed -2) with one change,
# rewards.time: -0.1 (docs/env.md "Rewards"): every step of flight costs 0.1, a tenth of what a
# step at v_max earns in progress. ppo_mc5km_rays_geodesic_overspeed, the same training seeds,
# is its ablation row.
# Why: the overspeed recipe's commonest failure is a stop near the goal (187 of its 1800 test
# missions; on development fields its seed 1 stops dead 24-40 m from the goal). Flown with
# actions sampled from the policy instead of its mean, seed 1 stalls near the goal on 6 of
# development fields 1320-1399 instead of 21: in training the noise carries the UAV on, slowly,
# and a slow arrival costs only the discount on the goal bonus, so training barely sees the stop
# the mean action makes. A cost of time makes a slow arrival dear. (On the plain geodesic recipe
# the same cost moved its creeping stalls to hovering under the goal: ppo_mc5km_rays_geodesic_time.)
#
# Declared before it trained, for training seeds 0-5 (3-5 under baselines/rl/replication/). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
# Rule, fixed before any field is flown with it: its six final models and the overspeed recipe's
# six fly development fields 1400-1479, which no rule or diagnosis has used (apf-marl eval
# --scenario monte_carlo_5km --split development --first-episode 1400 --episodes 80, one eval,
# --out baselines/rl/ppo_mc5km_rays_geodesic_overspeed_time_dev). It flies the 300 test fields if
# its six seeds have more safe successes there than the overspeed recipe's six. Otherwise no test
# field is flown with it.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {overspeed: -2.0, time: -0.1}}
timesteps: 2000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -0.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
progress_reward: geodesic
