# A fourth stage for the swarm curriculum with the collision-course block at D = 20 m that charges
# a buffer wider than L_safe: from each seed's ppo_swarm_mc5km_rays_course20_stage3_separation10
# final weights, 1 M agent-steps with a step closer than 15 m to another UAV charged -10 and one
# closer than 15 m to an obstacle -3 (the third stage: the same charges inside L_safe = 10 m), the
# learning rate falling linearly from 1e-4 to 0, field_stream 4 (training fields of its own).
# ppo_swarm_mc5km_rays_course20_stage4_more (the same stage with the zone at 10 m) is its ablation.
#   The zone is widened through the training scenario's uav.safe_distance, which in training sets
#   only the two charges' distance here (course_distance is 20 m explicitly; no closing charge).
#   Scoring keeps L_safe = 10 m.
# Why: the third stage still had 8 UAV-UAV collisions on the first 60 development fields at
# N = 16 (180 missions); a policy charged for passing within 15 m should pass wider, so that its
# errors land outside the UAVs' radii.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course20_stage3_separation10_seedS/model.zip
#
# Declared with its twin before either trained. Rule, fixed before any field is flown with them:
# each stage's three final models, and the third stage's, fly monte_carlo_5km_swarm's development
# fields with --set link.delay=0.1 --set link.drop=0.0 --split development, the first 60 at
# N = 16 and the first 60 at N = 8 (more than the earlier rules' 20, which were noisy). A stage flies
# the 100 test fields at N = 8, 4 and 16 if all four hold, summed over the seeds:
#   - fewer UAV-UAV collisions than the third stage's 8 on the 60 fields at N = 16;
#   - no more UAV-UAV collisions than the third stage on the 60 fields at N = 8;
#   - at least 2,184 UAVs at their goal on the 60 fields at N = 16;
#   - at least 1,110 UAVs at their goal on the 60 fields at N = 8 (the earlier bar, 370 of 480,
#     scaled to 1,440).
# If both pass, only the one with fewer UAV-UAV collisions over both N (on a tie, more UAVs at the
# goal at N = 16; then buffer15). Otherwise no test field is flown with either.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {uav: {safe_distance: 15.0}, rewards: {clearance: -3.0, separation: -10.0}}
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
