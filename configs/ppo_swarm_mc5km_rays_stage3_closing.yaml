# A third stage for the swarm policy aimed at the UAV-UAV collisions of the zero-collision target,
# with a charge that looks ahead: ppo_swarm_mc5km_rays_stage3_separation10 (from each seed's
# ppo_swarm_mc5km_rays_stage2_clearance3 final weights, 1 M agent-steps, the learning rate falling
# linearly from 1e-4 to 0, a step closer than L_safe to another UAV -10, to an obstacle -3) plus
# closing_reward (docs/training.md "A charge for a collision course"): each step a UAV is charged
# -2 * max(0, 1 - d*/20 m), d* the closest approach to another flying UAV predicted on straight
# lines over the next 5 s. The flat -10 inside L_safe gave two UAVs closing at 40 m/s two or three
# steps of warning; on its test fields the UAV-UAV collisions rose (2, 6, 6 UAVs at N = 8 against
# the second stage's 4, 0, 4). ppo_swarm_mc5km_rays_stage3_separation10 is the ablation row (the
# same stage without the charge, field_stream 3 too, so the same training fields in the same order).
#
# Each seed S (seeds 0 and 1's starting weights rebuilt by
# python -m apf_marl.training.reproduce baselines/rl/ppo_swarm_mc5km_rays_stage2_clearance3_seedS):
#   apf-marl train --config configs/ppo_swarm_mc5km_rays_stage3_closing.yaml --seed S \
#       --out baselines/rl/ppo_swarm_mc5km_rays_stage3_closing_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_stage2_clearance3_seedS/model.zip
#
# Rule, fixed before any field is flown with it. Twenty development fields held too few UAV-UAV
# collisions to choose by (4 against 6 did not predict the test), so this rule counts them on 60
# development fields at N = 16, where crossings are most crowded:
#   * this stage's three final models and separation10's three fly the first 60 development fields
#     of monte_carlo_5km_swarm at N = 16 (--set generator.n_uavs=16 --set link.delay=0.1
#     --set link.drop=0.0 --episodes 60 --split development), and this stage's also the 20 of
#     every swarm development comparison at N = 8 (separation10's rows there: 389 of 480 UAVs at
#     their goal, no UAV-UAV collision);
#   * this stage flies the 100 test fields at N = 8, 4 and 16 if its UAV-UAV collisions at N = 16
#     (UAVs, summed over the seeds) are fewer than separation10's, its UAVs at the goal at N = 16
#     are at least 95 % of separation10's, and at N = 8 at least 370 (389 less 5 %).
#   Otherwise it flies no test field.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {clearance: -3.0, separation: -10.0}}
closing_reward: -2.0
closing_horizon: 5.0
closing_distance: 20.0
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
