# A third stage for the swarm policy aimed at the UAV-UAV collisions, trained on denser crossings:
# ppo_swarm_mc5km_rays_stage3_separation10 (from each seed's ppo_swarm_mc5km_rays_stage2_clearance3
# final weights, 1 M agent-steps, the learning rate falling linearly from 1e-4 to 0, a step closer
# than L_safe to another UAV -10, to an obstacle -3) trained on crossings of 16 UAVs instead of 8
# (generator.n_uavs: 16; the policy reads 6 neighbour slots at any N, so its inputs are unchanged),
# with closing_reward -2 over 5 s and 20 m (docs/training.md "A charge for a collision course").
#
# Why: ppo_swarm_mc5km_rays_stage3_closing (a charge for a predicted collision course, trained at
# N = 8) did not pass its rule: 16 UAV-UAV collisions against separation10's 10 on 60 development
# fields at N = 16. Replayed on those development fields, its colliding pairs flew on at full
# speed and constant heading for the last 5 s while their predicted miss was 1-3 m: the policy
# does not turn away. On its training fields a collision course is rare (the charge was on for
# 0.6 % of UAV-steps), so the policy has little to learn from; twice the UAVs in the same
# crossing give it about four times the pairs.
#
# Declared before either trained, together with ppo_swarm_mc5km_rays_stage3_n16 (this without the
# closing charge) and ppo_swarm_mc5km_rays_stage3_n16_closing (with it, as in
# ppo_swarm_mc5km_rays_stage3_closing); separation10 is the ablation row of both. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_stage2_clearance3_seedS/model.zip
#
# Rule, fixed before any field is flown with them: both stages' three final models fly the first
# 60 development fields of monte_carlo_5km_swarm at N = 16 and the 20 at N = 8 (--set
# link.delay=0.1 --set link.drop=0.0 --split development; separation10's rows: 10 UAV-UAV
# collisions and 2,299 of 2,880 UAVs at their goal at N = 16, 389 of 480 at N = 8). A stage flies
# the 100 test fields at N = 8, 4 and 16 if its UAV-UAV collisions at N = 16 (UAVs, summed over the
# seeds) are fewer than 10, its UAVs at the goal at N = 16 at least 2,184 (95 % of 2,299) and at
# N = 8 at least 370 (389 less 5 %). If both pass, only the one with fewer UAV-UAV collisions at
# N = 16 (on a tie, more UAVs at the goal at N = 16; then n16). If neither passes, neither flies.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {clearance: -3.0, separation: -10.0}, generator: {n_uavs: 16}}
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
