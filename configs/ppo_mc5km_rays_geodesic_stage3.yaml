# A third stage for the geodesic recipe, with the second stage's rewards: from each seed's
# ppo_mc5km_rays_geodesic_then_clearance3_lrdecay weights (1 M agent-steps of the second stage,
# the checkpoint `apf-marl select` kept for every seed), 1 M agent-steps more with a step inside
# L_safe charged -3 as before and the learning rate falling linearly from 5e-5 to 0. It asks
# whether more of the same, in smaller steps, still gains; it is the ablation row of
# ppo_mc5km_rays_geodesic_stage3_clearance10, whose only change is the charge (-10).
#
# Declared together with ppo_mc5km_rays_geodesic_stage3_clearance10, before either trained.
# Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_then_clearance3_lrdecay_seedS/checkpoints/model_1000000_steps.zip
# Checkpoints at 0.5 and 1 M.
#
# Rule: that of ppo_mc5km_rays_geodesic_stage3_clearance10 (kept checkpoints above 103 of 120 on
# the 40 development fields; if both pass, only the better one is flown, this one on a tie).
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -3.0}}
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
