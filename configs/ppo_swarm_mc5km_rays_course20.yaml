# ppo_swarm_mc5km_rays_course with the collision-course block's threat distance D at 20 m
# (course_distance: 20, twice L_safe, the closing charge's D) instead of 5·L_safe = 50 m: the
# first of three stages that repeat its curriculum exactly otherwise (same seeds, fields, rewards
# and budgets):
#   ppo_swarm_mc5km_rays_course20 -> _course20_stage2_clearance3 -> _course20_stage3_separation10
# Why: the 50 m block removed the UAV-UAV collisions on the development fields but lost UAVs to
# obstacles, and its policies turn more everywhere (|turn| 0.11-0.28 of full scale against
# 0.08-0.10 without the block). With its third stage's policy on training fields (8 envs, 1,500
# steps), 7.5 % of UAV-steps carry a threat, and half of those threats are for a predicted miss
# above 30 m, three times L_safe, and 13 % for a neighbour that is not closing at all. A 20 m
# threshold flags only misses within twice L_safe.
# Ablation rows: ppo_swarm_mc5km_rays_course (D = 50 m) and ppo_swarm_mc5km_rays (no block).
# Declared with its two later stages and their rule (in the third stage's file) before any trained.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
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
course_features: true
course_distance: 20.0
