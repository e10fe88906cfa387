# ppo_mc5km_rays_geodesic with one change: geodesic_margin: 20.0, so the geodesic progress pays
# the shortest way round that keeps 20 m from every obstacle, twice L_safe (docs/training.md
# "Geodesic progress"). Aim: its successes inside L_safe. On the 40 development fields 9 of its
# 102 successful missions came 0.4-5.2 m inside L_safe: Φ's own path keeps exactly L_safe, so any
# slack in following it is an intrusion. A dearer L_safe (ppo_mc5km_rays_geodesic_clearance) cut
# them but left its policies hovering beside their goals; this pays the buffer instead of
# charging its absence. Same fields (train_fields_2km), inputs, network, PPO settings, 2 M
# agent-steps and seeds 0, 1, 2; ppo_mc5km_rays_geodesic is its ablation row.
#
# Rules, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their mean safe success beats
#    ppo_mc5km_rays_geodesic's 77.5 % (93 of 120);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` (0.5, 1, 1.5, 2 M) is
#    flown on the test fields if the kept ones total more than ppo_mc5km_rays_geodesic_devsel's
#    93 of 120.
algo: ppo
scenario: train_fields_2km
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
geodesic_margin: 20.0
