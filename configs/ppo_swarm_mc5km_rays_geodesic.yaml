# PPO from scratch for swarms paid for progress along the way round the obstacles:
# ppo_swarm_mc5km_rays's recipe (same training fields, rewards, inputs, network, PPO settings,
# 3 M agent-steps, seeds 0, 1, 2) with one change, progress_reward: geodesic (docs/training.md
# "Geodesic progress"). Declared after the single-UAV recipe with that change
# (ppo_mc5km_rays_geodesic) was scored on the test fields, before any swarm field was flown with
# it. ppo_swarm_mc5km_rays is its ablation row.
#
# Rule, fixed before any field is flown with it: the three seeds are flown on the 100 N = 8 test
# fields of monte_carlo_5km_swarm if their mean share of UAVs at their goal on the 20 development
# fields of baselines/rl/ppo_swarm_mc5km_rays_link_dev/default (N = 8, the scenario's own link)
# beats the best ppo_swarm_mc5km_rays seed's 75.6 % on those fields.
algo: ppo
scenario: train_swarm_5km
timesteps: 3000000
seed: 0
n_envs: 8
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 128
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
