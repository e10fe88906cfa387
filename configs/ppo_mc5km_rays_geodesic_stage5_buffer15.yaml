# A fifth stage for the geodesic recipe that charges a buffer wider than L_safe: from each seed's
# ppo_mc5km_rays_geodesic_stage4_clearance30 weights (the checkpoint `apf-marl select` kept for
# every seed, its 1 M final), 1 M agent-steps more with a step closer than 15 m to an obstacle
# charged -30 (the fourth stage: closer than L_safe = 10 m), the learning rate falling linearly
# from 5e-5 to 0, on the training fields of ppo_mc5km_rays_geodesic_stage5_clearance30
# (field_stream 5). That stage (the same fields, charges, schedule and budget, the zone at 10 m)
# is the ablation row.
#   The zone is widened through the training scenario's uav.safe_distance, which in training sets
#   only the clearance charge's distance (and the geodesic path's margin, held at 10 m here by
#   geodesic_margin). Scoring keeps L_safe = 10 m.
# Why: the fourth stage's test failures are mostly successes inside L_safe (loose success 96.0,
# 97.3, 97.7 % against safe success 84.3, 86.3, 96.0 %); on the development fields its fifth
# stages let more successes inside L_safe (12 and 17 of 120, against 5). A policy charged for
# coming within 15 m should pass with its errors landing outside 10 m.
#
# Declared before it trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage4_clearance30_seedS/checkpoints/model_1000000_steps.zip
# Rule, fixed before any field is flown with it: this stage's three final models and the fourth
# stage's three kept models fly the first 100 development fields (apf-marl eval --scenario
# monte_carlo_5km --episodes 100 --split development; 60 of them never used to choose anything).
# The final models fly the 300 test fields if they total more safe successes there than the fourth
# stage's. Otherwise no test field is flown with it.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {uav: {safe_distance: 15.0}, rewards: {clearance: -30.0}}
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 5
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
