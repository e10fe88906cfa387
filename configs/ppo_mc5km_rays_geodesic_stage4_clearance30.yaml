# A fourth stage for the geodesic recipe, with a step inside L_safe charged -30, not -10: from
# each seed's ppo_mc5km_rays_geodesic_stage3_clearance10 weights (1 M agent-steps of the third
# stage, the checkpoint `apf-marl select` kept for every seed), 1 M agent-steps more with the
# learning rate falling linearly from 5e-5 to 0. Aim: the margin again. The third stage's seeds
# reach the goal on 96.3, 96.3 and 95.3 % of the 300 test fields but safely on 82.3, 84.3 and
# 89.7 %. Raising the charge from -3 to -10 gained (107 against 103 kept on the development
# fields, and on the test fields 15 and 22 fields net for seeds 0 and 2), while more of the
# same at -3 lost (97). One change against the third stage; its kept weights, the start, are
# the ablation row.
#
# Declared before it trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage3_clearance10_seedS/checkpoints/model_1000000_steps.zip
# Checkpoints at 0.5 and 1 M.
#
# Rule, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe): each seed's
# checkpoint kept by `apf-marl select --checkpoints-only` (0.5 or 1 M) is flown on the 300 test
# fields if the kept ones total more than the third stage's 107 of 120.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -30.0}}
timesteps: 1000000
seed: 0
n_envs: 32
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
