# A fourth stage for the swarm curriculum with the collision-course block, from each seed's
# ppo_swarm_mc5km_rays_course_stage3_separation10 final weights: 1 M agent-steps, the learning
# rate falling linearly from 1e-4 to 0, field_stream 4 (training fields of its own), a step closer
# than L_safe to another UAV charged -10 and one closer than L_safe to an obstacle charged -3.0.
#   clearance10: the obstacle charge of the single-UAV third stage (-10; -3 before), aimed at the
#     obstacle collisions; more: the third stage's charges unchanged, 1 M agent-steps more (the
#     block adds 30 inputs, and the policy may need longer with them). Each is the other's ablation.
# Why: on the development fields the third stage with the block had no UAV-UAV collision in 180
# missions at N = 16 (separation -10 without it: 10), but brought 2,159 UAVs home there (bar
# 2,184) and 341 at N = 8 (bar 370), with more UAVs into obstacles (493 against 346 at N = 16)
# and, for seed 1, many still flying at the time limit.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course_stage3_separation10_seedS/model.zip
#
# Declared with its twin before either trained. Rule, fixed before any field is flown with them:
# the third stage's (ppo_swarm_mc5km_rays_course_stage3_separation10), on the same development
# fields: the three final models of a stage fly the 100 test fields at N = 8, 4 and 16 if they have
# fewer than 10 UAV-UAV collisions on the first 60 development fields at N = 16, at least 2,184
# UAVs at their goal there and at least 370 on the first 20 at N = 8. If both pass, only the one
# with fewer UAV-UAV collisions at N = 16 (on a tie, more UAVs at the goal there; then clearance10).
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
