# ppo_mc5km_rays_geodesic_clearance with one change: progress_reward: geodesic_climb, the geodesic
# progress with the altitude difference costed at the steepest flight-path angle (docs/training.md
# "Geodesic progress"). Aim: what the clearance recipe lost. On the 40 development fields it cut
# the successes that came inside L_safe from ppo_mc5km_rays_geodesic's 9 to 1, but 49 of its 120
# missions stalled near the goal; of the 11 of those looked at, 11 hovered at speed 0 within 35 m
# of the goal horizontally and 16-119 m above or below it. A UAV cannot climb in place, and under
# the quadrature the spiral up to the goal is first paid little; under the climb bound each metre
# of it is a metre of progress. Same fields (train_fields_2km_clearance), inputs, network, PPO
# settings, 2 M agent-steps and seeds 0, 1, 2; ppo_mc5km_rays_geodesic_clearance is its ablation
# row.
#
# Rules, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their mean safe success beats
#    ppo_mc5km_rays_geodesic's 77.5 % (93 of 120);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` (0.5, 1, 1.5, 2 M) is
#    flown on the test fields if the kept ones total more than ppo_mc5km_rays_geodesic_devsel's
#    93 of 120.
algo: ppo
scenario: train_fields_2km_clearance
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
progress_reward: geodesic_climb
