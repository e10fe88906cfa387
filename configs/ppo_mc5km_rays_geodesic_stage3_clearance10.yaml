# A third stage for the geodesic recipe, with a step inside L_safe charged -10, not -3: from
# each seed's ppo_mc5km_rays_geodesic_then_clearance3_lrdecay weights (1 M agent-steps of the
# second stage, the checkpoint `apf-marl select` kept for every seed), 1 M agent-steps more with
# the learning rate falling linearly from 5e-5 to 0. Aim: the second stage's margin. On the 300
# test fields its seeds reach the goal on 95.0, 98.0 and 94.7 % of the fields but safely on
# only 77.3, 85.0 and 82.3 %: most of what it lacks against the negotiated APF (99.3 %) is
# missions that came closer than L_safe and still arrived. From scratch a charge of -5 made the
# policy timid (ppo_mc5km_rays_geodesic_clearance: 36 of 120); here it refines a policy that
# already flies, with small steps. ppo_mc5km_rays_geodesic_stage3 (the same stage with the
# charge unchanged at -3) is its ablation row.
#
# Declared together with ppo_mc5km_rays_geodesic_stage3, before either trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_then_clearance3_lrdecay_seedS/checkpoints/model_1000000_steps.zip
# Same training fields generator (fresh fields), inputs, network and PPO settings otherwise;
# checkpoints at 0.5 and 1 M.
#
# Rule, fixed before any field is flown with them (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe): each seed's
# checkpoint kept by `apf-marl select --checkpoints-only` (0.5 or 1 M) is flown on the 300 test
# fields if the kept ones total more than the second stage's 103 of 120. If both third stages
# pass, only the one with the most kept safe successes is flown (on a tie, the one with fewer
# changes: ppo_mc5km_rays_geodesic_stage3).
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -10.0}}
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
