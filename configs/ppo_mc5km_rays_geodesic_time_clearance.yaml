# ppo_mc5km_rays_geodesic_time with a step closer than L_safe to an obstacle charged -5, not -1
# (scenario overrides of train_fields_2km; docs/training.md). Aim: the missions the geodesic
# recipe completes inside L_safe. On the development fields the charge of -1 nets about 0 against
# the progress a step pays, so more training only cuts closer (ppo_mc5km_rays_geodesic_4m: 25 of
# its 113 successes inside L_safe against 9 of 102 at 2 M); -5 alone
# (ppo_mc5km_rays_geodesic_clearance) removed those but left 49 missions hovering short of the
# goal, which earned nothing and cost nothing. With the time term a hover costs 0.1 a step, so
# the two charges are tried together. Same fields, inputs, network, PPO settings, 2 M agent-steps
# and seeds; ppo_mc5km_rays_geodesic_time and ppo_mc5km_rays_geodesic_clearance are its
# ablation rows.
#
# Rules, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their safe successes total more than
#    ppo_mc5km_rays_geodesic's 93 of 120 (77.5 %);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` (0.5, 1, 1.5, 2 M) is
#    flown on the test fields if the kept ones total more than the same 93.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {time: -0.1, clearance: -5.0}}
timesteps: 2000000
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
