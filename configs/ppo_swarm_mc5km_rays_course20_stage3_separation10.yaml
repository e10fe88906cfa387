# The third stage of the curriculum with the collision-course block at D = 20 m: exactly
# ppo_swarm_mc5km_rays_course_stage3_separation10 (1 M agent-steps, the learning rate falling
# linearly from 1e-4 to 0, a step closer than L_safe to another UAV charged -10, to an obstacle -3,
# field_stream 3) with course_distance 20, from each seed's
# ppo_swarm_mc5km_rays_course20_stage2_clearance3 final weights.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course20_stage2_clearance3_seedS/model.zip
#
# Declared with configs/ppo_swarm_mc5km_rays_course20.yaml and _course20_stage2_clearance3.yaml,
# before any of them trained, after the rows of the 50 m block's third and fourth stages.
# Rule, fixed before any field is flown with it (the bars of ppo_swarm_mc5km_rays_course):
# the three final models of this stage fly monte_carlo_5km_swarm's development fields with
# --set link.delay=0.1 --set link.drop=0.0 --split development, the first 60 at N = 16 and the
# first 20 at N = 8. They fly the 100 test fields at N = 8, 4 and 16 if all three hold:
#   - fewer than 10 UAV-UAV collisions (UAVs, summed over the seeds) on the 60 fields at N = 16;
#   - at least 2,184 UAVs at their goal there;
#   - at least 370 UAVs at their goal on the 20 fields at N = 8.
# Otherwise no test field is flown with it.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {clearance: -3.0, separation: -10.0}}
timesteps: 1000000
seed: 0
n_envs: 8
checkpoint_every: 500000
field_stream: 3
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
