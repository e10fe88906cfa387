# PPO from scratch with the surface features and a longer horizon, declared before training:
# ppo_mc5km_rays's recipe with the discount raised from 0.99 to 0.999, nothing else changed. At
# dt 0.1 s and 20 m/s a discount gamma looks about 1/(1 - gamma) steps ahead: 100 steps (200 m)
# at 0.99, less than a U-shape's 300-600 m depth, so backing out of a U costs progress now for a
# goal the learner barely sees; 1,000 steps (2 km) at 0.999. Not a baseline: on 40 development
# fields its three seeds reached 10.0, 22.5 and 7.5 % safe success against ppo_mc5km_rays's 50.0,
# 70.0 and 52.5 %, most failures now stalls within 400 m of the goal (baselines/rl/INTRO.md), so
# it was never flown on a test field.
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
gamma: 0.999
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -0.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
