# Residual PPO on T-APF for one UAV, declared before training: the policy reads ppo_mc5km_rays's
# inputs (the bounds and surface blocks, with T-APF's command appended) and adds alpha*r to
# T-APF's [v, omega, mu]. Aim: T-APF's safe success (49.0 % on the 300 test fields; its failures
# are stalls near the goal and in U-shapes) raised with a paired test that excludes no change.
# alpha 1.0 so that a correction can turn the UAV against T-APF's command (a U is left by flying
# away from the goal), a quiet start (sigma 0.22), 1 M agent-steps on ppo_mc5km's training fields
# and rewards (train_fields_2km). Not a baseline: on 40 development fields its three seeds reached
# 25.0, 30.0 and 30.0 % safe success against T-APF's 50.0 % (3-14 missions a seed out of bounds),
# so it was never flown on a test field (baselines/rl/INTRO.md).
algo: ppo
scenario: train_fields_2km
residual: t_apf
alpha: 1.0
timesteps: 1000000
seed: 0
n_envs: 32
checkpoint_every: 250000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
