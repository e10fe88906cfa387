# A second stage for the swarm policy with dearer safety charges: ppo_swarm_mc5km_rays_stage2_lrdecay
# (from each seed's ppo_swarm_mc5km_rays final weights, 1 M agent-steps, the learning rate
# falling linearly from 1e-4 to 0) with a step closer than L_safe to an obstacle charged -3 and
# a step closer than L_safe to another UAV charged -3 (both -1 before): the single-UAV second
# stage's charge, applied to both kinds of near miss. Aim: the UAVs that hit obstacles and the
# UAV-UAV collisions of the zero-collision target. ppo_swarm_mc5km_rays_stage2_lrdecay is its
# ablation row.
#
# Declared before it trained, together with ppo_swarm_mc5km_rays_stage2_lrdecay.
# Each seed S (seeds 0 and 1's starting weights rebuilt by
# python -m apf_marl.training.reproduce baselines/rl/ppo_swarm_mc5km_rays_seedS):
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_seedS/model.zip
#
# Rule, fixed before any field is flown with it: the final models of both stages and the
# starting weights of every seed fly the 20 development fields of monte_carlo_5km_swarm at N = 8
# (apf-marl eval ... --scenario monte_carlo_5km_swarm --set generator.n_uavs=8 --set
# link.delay=0.1 --set link.drop=0.0 --episodes 20 --split development, the fields and link of
# ppo_swarm_mc5km_rays_link_dev/default and ppo_swarm_mc5km_rays_geodesic_dev). A stage's three
# final models fly the 100 test fields at N = 8 if their UAVs at the goal total more than the
# starting weights' on those fields; if both stages pass, only the one with more UAVs at the goal
# (on a tie, fewer UAV-UAV collisions; then ppo_swarm_mc5km_rays_stage2_lrdecay).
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
