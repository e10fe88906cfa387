# A seventh stage for the geodesic recipe that explores quietly: from each seed's
# ppo_mc5km_rays_geodesic_stage6_buffer15_more final weights, 1 M agent-steps more at the same
# charges (a step closer than 15 m to an obstacle charged -30, rewards.buffer) with the policy's
# log sigma set back to -3.0 (sigma 0.05; the sixth stage ended at 0.32-0.35; reset_log_std),
# the learning rate falling linearly from 5e-5 to 0, on training fields of its own
# (field_stream 7). Its twin, ppo_mc5km_rays_geodesic_stage7_more (the same with the sixth
# stage's own log sigma), is its ablation row, declared with it under the same rule.
# Why: the sixth stage's seed 0 circles its goal 10-15 m away at 6 m/s on all 9 of its "stalls
# near the goal" on the first 100 development fields (at 0.5 rad/s the tightest circle at 6 m/s
# has a 12 m radius; the goal radius is 10 m). Flown with its own noise (sigma 0.35) it reached
# the goal on all four of those fields tried, twice each: in training the noise breaks the
# circle that the deterministic policy flown in evaluation keeps. At sigma 0.05 training should
# see the circle and pay for it in goals not reached.
#
# Declared before it trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage6_buffer15_more_seedS/model.zip
# Rule, fixed before any field is flown with either: both stages' three final models fly the
# first 100 development fields (apf-marl eval --scenario monte_carlo_5km --episodes 100 --split
# development), where the sixth stage scored 278 safe successes (87, 93, 98). This stage flies the
# 300 test fields if it has more safe successes there than both the sixth stage and its twin.
# The twin flies them if it has more than both the sixth stage and this stage. Otherwise no test
# field is flown with them.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -30.0, buffer: 15.0}}
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 7
checkpoint_every: 500000
learning_rate: 0.00005
learning_rate_schedule: linear
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -3.0
reset_log_std: true
net_arch: [128, 128]
bounds_features: true
surface_features: true
progress_reward: geodesic
geodesic_margin: 10.0
