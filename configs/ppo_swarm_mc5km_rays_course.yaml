# PPO from scratch for swarms that reads each neighbour's predicted closest approach:
# ppo_swarm_mc5km_rays' recipe (same training fields, rewards, network, seeds and 3 M agent-steps)
# plus the collision-course block (course_features, docs/training.md: per neighbour slot a
# threat, its urgency and the side it passes on, from the dead-reckoned closest point of approach).
# The first of three stages that repeat the flown swarm curriculum with the block:
#   ppo_swarm_mc5km_rays_course -> ppo_swarm_mc5km_rays_course_stage2_clearance3
#   -> ppo_swarm_mc5km_rays_course_stage3_separation10
# Why: replayed on development fields, the shipped swarm policies fly into each other at constant
# heading with a predicted miss of 1-3 m, and on a collision course they turn barely harder than
# elsewhere (examples/collision_course_response.py); a charge for such a course and denser
# crossings did not change that. The input size changes, so it trains from scratch.
# The ablation row is ppo_swarm_mc5km_rays (and its stages), the same curriculum without the block.
# The rule that decides whether the last stage flies the test fields is in
# configs/ppo_swarm_mc5km_rays_course_stage3_separation10.yaml, declared with this file before
# any of them trained.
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
