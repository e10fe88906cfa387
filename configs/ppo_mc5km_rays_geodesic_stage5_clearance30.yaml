# A fifth stage for the geodesic recipe at the fourth stage's charges (a step inside L_safe
# -30, a collision -200): from each seed's ppo_mc5km_rays_geodesic_stage4_clearance30 weights
# (1 M agent-steps of the fourth stage, the checkpoint `apf-marl select` kept for every seed),
# 1 M agent-steps more on fresh training fields with the learning rate falling linearly from
# 5e-5 to 0. The ablation of ppo_mc5km_rays_geodesic_stage5_clearance100's charges: what more
# training alone gives.
#
# field_stream: 5 draws training fields of its own: the third and fourth stages both started
# from weights of 1 M agent-steps and so trained on the same fields in the same order.
#
# Declared before it trained, together with ppo_mc5km_rays_geodesic_stage5_clearance100. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage4_clearance30_seedS/checkpoints/model_1000000_steps.zip
# Checkpoints at 0.5 and 1 M.
#
# Rule: the one written in ppo_mc5km_rays_geodesic_stage5_clearance100.yaml (kept total more
# than the fourth stage's 111 of 120 on the 40 development fields; of two that pass, only the
# better is flown on the test fields).
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -30.0}}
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
