# An eighth stage for the geodesic recipe on the fields it is scored on: from each seed's
# ppo_mc5km_rays_geodesic_stage7_more final weights, 1 M agent-steps more at the same charges (a
# collision or a bounds exit -200, a step closer than 15 m to an obstacle -30, rewards.buffer) on
# monte_carlo_5km's own generator (5000 m x 5000 m, 6000 steps) drawn only from training reset
# seeds (apf_marl.training.splits), the learning rate falling linearly from 5e-5 to 0, training
# fields of its own (field_stream 8). One change, the training fields; its twin,
# ppo_mc5km_rays_geodesic_stage8_more (the same on train_fields_2km), is its ablation row,
# declared with it under the same rule.
# Why: the six seeds' seventh stages flew development fields 680-839 (its bounds exits were first
# seen on test fields: the replication's seed 5 left through the bounds on 55 of them; these
# development fields were flown to look for them where a fix may be sought;
# baselines/rl/ppo_mc5km_rays_geodesic_stage7_six_seeds_dev). Seed 5 left through the bounds on
# 15 of its first 103 of those fields, and every one traced (fields 680, 688, 696, 741) left
# through the floor, far from any obstacle (closest 32-152 m, never inside the 15 m buffer):
# from about 85 m it sinks at about 1.5 m/s until it reaches the ground 1.5-4 km into a mission.
# The policy sees the floor as min(z, 400 m)/400 m and the goal's height only through the goal
# direction, whose vertical part is under 0.03 while the goal is kilometres away; the 2 km
# training fields end before such a sink reaches the ground. 5 km fields let it.
#
# Declared before it trained, for all six training seeds (0-2 and the replication's 3-5). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage7_more_seedS/model.zip
# (seeds 3-5: under baselines/rl/replication/ for both folders).
# Rule, fixed before any field is flown with either stage: the seventh stage's and both eighth
# stages' six final models fly development fields 840-999 (apf-marl eval --scenario
# monte_carlo_5km --split development --first-episode 840 --episodes 160), which nothing has
# flown. This stage flies the 300 test fields (and 300 fields of master seed 4000, which nothing
# has flown, because the failure it aims at was first seen on test fields) if its six seeds have
# more safe successes there than both the seventh stage's and its twin's. The twin flies them if
# it has more than both the seventh stage and this stage. Otherwise no test field is flown with
# either. The target "within 5 points of the negotiated APF" is then judged on the six seeds'
# IQM on the 300 test fields.
algo: ppo
scenario: monte_carlo_5km
scenario_overrides: {rewards: {collision: -200.0, clearance: -30.0, buffer: 15.0}}
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 8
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
log_std_init: -0.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
progress_reward: geodesic
geodesic_margin: 10.0
