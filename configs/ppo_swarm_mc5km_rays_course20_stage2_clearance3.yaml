# The second stage of the curriculum with the collision-course block at D = 20 m: exactly
# ppo_swarm_mc5km_rays_stage2_clearance3 (1 M agent-steps, the learning rate falling linearly from
# 1e-4 to 0, a step closer than L_safe to an obstacle or to another UAV charged -3), from each
# seed's ppo_swarm_mc5km_rays_course20 final weights. Declared with
# configs/ppo_swarm_mc5km_rays_course20.yaml and its rule (in the third stage's file).
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course20_seedS/model.zip
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {clearance: -3.0, separation: -3.0}}
timesteps: 1000000
seed: 0
n_envs: 8
checkpoint_every: 500000
learning_rate: 0.0001
learning_rate_schedule: linear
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
