# A third stage for the swarm policy aimed at the UAV-UAV collisions of the zero-collision target:
# from each seed's ppo_swarm_mc5km_rays_stage2_clearance3 final weights, 1 M agent-steps with the
# learning rate falling linearly from 1e-4 to 0, a step closer than L_safe to another UAV charged
# -10 (-3 in the second stage; a step closer than L_safe to an obstacle stays -3, a collision
# -200). The second stage cut the UAVs that hit obstacles, but more UAVs now reach the crossing
# and its test fields saw 4, 0 and 4 UAV-UAV collisions at N = 8.
#
# field_stream: 3 draws training fields of its own.
#
# Declared before it trained, together with ppo_swarm_mc5km_rays_stage3_separation30 (the same stage at
# the other charge); ppo_swarm_mc5km_rays_stage2_clearance3 (the start) is the ablation row of both.
# Each seed S (seeds 0 and 1's starting weights rebuilt by
# python -m apf_marl.training.reproduce baselines/rl/ppo_swarm_mc5km_rays_stage2_clearance3_seedS):
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_stage2_clearance3_seedS/model.zip
#
# Rule, fixed before any field is flown with it: the final models of both third stages fly the
# 20 development fields of monte_carlo_5km_swarm at N = 8 and at N = 16, and the start's final
# models at N = 16 (its N = 8 rows are in ppo_swarm_mc5km_rays_stage2_dev), all with
# --set link.delay=0.1 --set link.drop=0.0 --episodes 20 --split development (the fields and link
# of every swarm development comparison). A stage's three final models fly the 100 test fields
# at N = 8, 4 and 16 if their UAV-UAV collisions, summed over the three seeds and both sizes, are
# fewer than the start's, and their UAVs at the goal at N = 8 total at least 357 (the start's 376
# less 5 %). If both pass, only the one with fewer UAV-UAV collisions (on a tie, more UAVs at the
# goal at N = 8; then separation10). If neither passes, neither is flown on a test field.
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
