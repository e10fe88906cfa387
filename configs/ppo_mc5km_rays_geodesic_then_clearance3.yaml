# A second stage for ppo_mc5km_rays_geodesic: a step closer than L_safe to an obstacle charged -3,
# not -1. Aim: the missions the geodesic recipe completes inside L_safe (9 of its 102 successes on
# the development fields; 25 of 113 after 4 M agent-steps at -1), where -1 nets about 0 against
# the progress a step pays. -5 from the start (ppo_mc5km_rays_geodesic_clearance) left 49
# missions hovering short of the goal before the policy had learnt to reach one; here the charge
# comes after it has. Its ablation: ppo_mc5km_rays_geodesic_4m, the same runs continued at -1
# (its 3 M checkpoints, 1 M agent-steps on: 26 + 22 + 35 = 83 safe successes of 120).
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
scenario_overrides: {rewards: {clearance: -3.0}}
timesteps: 1000000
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
