# ppo_mc5km_rays_geodesic with one change: every step of flight costs 0.1 (rewards.time, a
# scenario override of train_fields_2km; docs/training.md). Aim: the near-goal stalls of the
# geodesic recipe on the development fields (seed 0: 8 of 40 missions hovering at speed 0 short
# of the goal). Without a time term a UAV that stops earns 0 a step and loses only the discount
# on the goal bonus; at -0.1 a stop costs about 10 over PPO's 100-step horizon (0.1 / (1 - 0.99)),
# a tenth of the progress a step at full speed pays, and far less than a collision's -200, so a
# crash never pays better than waiting. Same fields, inputs, network, PPO settings, 2 M agent-steps
# and seeds; ppo_mc5km_rays_geodesic is its ablation row.
#
# Rules, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their safe successes total more than
#    ppo_mc5km_rays_geodesic's 93 of 120 (77.5 %);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` (0.5, 1, 1.5, 2 M) is
#    flown on the test fields if the kept ones total more than the same 93.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {time: -0.1}}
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
