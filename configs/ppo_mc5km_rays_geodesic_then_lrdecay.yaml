# A second stage for ppo_mc5km_rays_geodesic with the learning rate falling linearly from 1e-4 to
# 0, the rewards unchanged. Aim: the spread between checkpoints of one run (seed 1 of
# ppo_mc5km_rays_geodesic_4m: 37, 31, 22, 34, 29 safe successes of 40 at 2, 2.5, 3, 3.5, 4 M),
# which a constant step size keeps up. ppo_mc5km_rays_geodesic_4m (constant 3e-4) is its ablation.
#
# Declared together with ppo_mc5km_rays_geodesic_then_{clearance3,clearance3_lrdecay,lrdecay}
# (three second stages of one curriculum), before any of them trained. Each seed S starts from
# the 2 M agent-step weights of ppo_mc5km_rays_geodesic_seedS (its final model):
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_seedS/checkpoints/model_2000000_steps.zip
# 1 M agent-steps more on the same training fields (fresh ones: the seed counts the 2 M), same
# inputs, network and PPO settings otherwise; checkpoints at 0.5 and 1 M.
#
# Rule, fixed before any field is flown with them (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe): each seed's
# checkpoint kept by `apf-marl select --checkpoints-only` (0.5 or 1 M, the final model) is flown
# on the 300 test fields if the kept ones total more than ppo_mc5km_rays_geodesic's 93 of 120.
# If more than one of the three stages passes, only the one with the most kept safe successes is
# flown (on a tie, the one with fewer changes).
algo: ppo
scenario: train_fields_2km
timesteps: 1000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0001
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
