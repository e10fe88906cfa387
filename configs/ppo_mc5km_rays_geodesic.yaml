# PPO from scratch paid for progress along the way around the obstacles: ppo_mc5km_rays's recipe
# (same training fields, inputs, network, PPO settings, 2 M agent-steps, seeds 0, 1, 2) with one
# change, progress_reward: geodesic (docs/training.md "Geodesic progress"): the progress term is
# the reduction of the shortest path to the goal that keeps L_safe from the obstacles, not of the
# straight-line distance, so that backing out of a U-shape is progress. Aim: the stalls in
# U-shapes that end most of ppo_mc5km_rays's failed missions. ppo_mc5km_rays is its ablation row.
#
# Rules, fixed before any field is flown with it (40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their mean safe success beats
#    ppo_mc5km_rays's 57.5 % (69 of 120);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` (0.5, 1, 1.5, 2 M) is
#    flown on the test fields if the kept ones total more than ppo_mc5km_rays_devsel's 87 of 120.
algo: ppo
scenario: train_fields_2km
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
