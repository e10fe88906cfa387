# The third stage of the swarm curriculum with the collision-course block: exactly
# ppo_swarm_mc5km_rays_stage3_separation10 (1 M agent-steps, the learning rate falling linearly from
# 1e-4 to 0, a step closer than L_safe to another UAV charged -10, to an obstacle -3, field_stream 3),
# from each seed's ppo_swarm_mc5km_rays_course_stage2_clearance3 final weights.
# ppo_swarm_mc5km_rays_stage3_separation10 (the flown stage, without the block) is its ablation row.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course_stage2_clearance3_seedS/model.zip
#
# Declared with configs/ppo_swarm_mc5km_rays_course.yaml and _course_stage2_clearance3.yaml,
# before any of them trained. The rule is that of the 16-UAV stages (ppo_swarm_mc5km_rays_stage3_n16),
# against the same rows of separation -10.
# Rule, fixed before any field is flown with it: the three final models of this stage fly
# monte_carlo_5km_swarm's development fields with --set link.delay=0.1 --set link.drop=0.0
# --split development, the first 60 at N = 16 (--episodes 60) and the first 20 at N = 8
# (--episodes 20). They fly the 100 test fields at N = 8, 4 and 16 if all three hold:
#   - fewer than 10 UAV-UAV collisions (UAVs, summed over the seeds) on the 60 fields at N = 16
#     (separation -10's three models: 10, ppo_swarm_mc5km_rays_stage3_closing_dev_n16/separation10);
#   - at least 2,184 UAVs at their goal there (separation -10's 2,299 less 5 %);
#   - at least 370 UAVs at their goal on the 20 fields at N = 8 (separation -10's 389 less 5 %).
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
