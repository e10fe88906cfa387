# ppo_swarm_mc5km_rays with the padding slots left out of PPO's losses (mask_padding,
# docs/training.md "The VecEnv adapters"). One change; ppo_swarm_mc5km_rays is its ablation row.
# Why: a UAV that has ended keeps its slot as padding until its world resets, and those samples
# (33-43 % of each rollout in the masked swarm residual runs) had been in PPO's batch, their
# advantages normalised with the real ones and pushed through weights shared by every input.
# Declared after residual_swarm_mc5km_buffer15_masked's development rows (masking did not save
# that residual) and before any field was flown with this recipe.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it: the three final models fly the 20 swarm
# development fields at N = 8 (--set link.delay=0.1 --set link.drop=0.0 --split development,
# ppo_swarm_mc5km_rays_stage2_dev's comparison, where ppo_swarm_mc5km_rays's three seeds bring
# 333 of 480 UAVs to their goals with no UAV-UAV collision). They fly the 100 test fields at
# N = 8, 4 and 16 if they bring more than 333 home there with no UAV-UAV collision.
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
mask_padding: true
