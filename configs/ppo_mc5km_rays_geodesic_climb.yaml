# ppo_mc5km_rays_geodesic with one change, progress_reward: geodesic_climb (docs/training.md "The
# climb bound"): Φ costs the altitude still to climb or descend at the steepest flight-path
# angle, so a spiral that climbs to a goal overhead is paid as progress. Aim: the stalls short of
# the goal. On the development fields ppo_mc5km_rays_geodesic_time's seed 0 ended 16 missions
# hovering at speed 0, 2-4 m beside the goal and 20-39 m below it (6 of 6 looked at), and
# ppo_mc5km_rays_geodesic's seed 0 ended 8 creeping at 2-4 m/s 43-194 m from the goal, most of
# them below it; with the dearer L_safe the climb bound cut such stalls from 49 to 18
# (ppo_mc5km_rays_geodesic_clearance_climb), but it was never tried on the plain recipe. Same
# fields and rewards, inputs, network, PPO settings, 2 M agent-steps and seeds;
# ppo_mc5km_rays_geodesic is its ablation row.
#
# Rules, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development, the same fields as every declared recipe):
# 1. the final models are flown on the 300 test fields if their safe successes total more than
#    ppo_mc5km_rays_geodesic's 93 of 120 (77.5 %);
# 2. each seed's checkpoint kept by `apf-marl select --checkpoints-only` (0.5, 1, 1.5, 2 M) is
#    flown on the test fields if the kept ones total more than the same 93.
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
progress_reward: geodesic_climb
