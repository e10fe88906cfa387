# ppo_mc5km_rays_geodesic trained on: the same runs resumed from their 2 M agent-step checkpoint
# to 4 M (a resume draws fresh training fields from the checkpoint's step). One change: the
# budget. Aim: the recipe's training success was still rising at 2 M (last 25 updates: seed 0
# 0.75 -> 0.78, seed 1 0.83 -> 0.92), so the 2 M budget may stop it short; the failures it would
# remove are the ones on the development fields (inside L_safe, near-goal stalls of seed 0).
# ppo_mc5km_rays_geodesic (2 M) is its ablation row.
#
# Each run folder starts as a copy of ppo_mc5km_rays_geodesic_seedS's train_config.yaml, logs/
# and checkpoints/model_2000000_steps.zip, then
#   apf-marl train --config configs/ppo_mc5km_rays_geodesic_4m.yaml --seed S \
#       --out baselines/rl/ppo_mc5km_rays_geodesic_4m_seedS --resume
#
# Rules, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their safe successes total more than
#    ppo_mc5km_rays_geodesic's 93 of 120 (77.5 %);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` among 2, 2.5, 3, 3.5 and
#    4 M is flown on the test fields if the kept ones total more than the same 93 (the copied 2 M
#    checkpoint is flown again from the new folder, so its rows must repeat the earlier ones).
algo: ppo
scenario: train_fields_2km
timesteps: 4000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0003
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
