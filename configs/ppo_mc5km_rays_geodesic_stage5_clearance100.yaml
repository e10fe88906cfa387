# A fifth stage for the geodesic recipe: a step inside L_safe charged -100, not -30, and a
# collision -1000, not -200, from each seed's ppo_mc5km_rays_geodesic_stage4_clearance30 weights
# (1 M agent-steps of the fourth stage, the checkpoint `apf-marl select` kept for every seed),
# 1 M agent-steps more with the learning rate falling linearly from 5e-5 to 0. Aim: the margin,
# again. The fourth stage's seeds reach the goal on 96.0, 97.3 and 97.7 % of the 300 test fields
# but safely on 84.3, 86.3 and 96.0 %; each raise of the L_safe charge so far (-3, -10, -30)
# gained. The collision charge rises with it so that crashing never costs less than staying
# inside L_safe: a collision costs ten steps inside L_safe here (6.7 at -30 and -200), where
# -100 alone would make a collision cheaper than two steps inside.
#
# field_stream: 5 draws training fields of its own: the third and fourth stages both started
# from weights of 1 M agent-steps and so trained on the same fields in the same order.
#
# Declared before it trained, together with ppo_mc5km_rays_geodesic_stage5_clearance30 (the same
# stage at the fourth stage's charges: more training on fresh fields, the ablation of the charge).
# Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage4_clearance30_seedS/checkpoints/model_1000000_steps.zip
# Checkpoints at 0.5 and 1 M.
#
# Rule, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe): each seed's
# checkpoint kept by `apf-marl select --checkpoints-only` (0.5 or 1 M) is flown on the 300 test
# fields if the kept ones total more than the fourth stage's 111 of 120; if both fifth stages
# pass, only the one with more kept (on a tie, the one with fewer inside L_safe among the final
# models' successes; then this one) is flown.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -100.0, collision: -1000.0}}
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
