# A fourth stage for the swarm curriculum with the collision-course block at D = 20 m, the twin and
# ablation of ppo_swarm_mc5km_rays_course20_stage4_buffer15: the same stage with the third stage's
# charges unchanged (a step closer than L_safe = 10 m to another UAV -10, to an obstacle -3), so
# what 1 M agent-steps more on fresh fields give alone: from each seed's
# ppo_swarm_mc5km_rays_course20_stage3_separation10 final weights, the learning rate falling
# linearly from 1e-4 to 0, field_stream 4.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course20_stage3_separation10_seedS/model.zip
#
# Declared with its twin before either trained. Rule: the one written in
# ppo_swarm_mc5km_rays_course20_stage4_buffer15.yaml.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {clearance: -3.0, separation: -10.0}}
timesteps: 1000000
seed: 0
n_envs: 8
checkpoint_every: 500000
field_stream: 4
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
