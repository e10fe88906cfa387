# The twin of ppo_mc5km_rays_geodesic_stage10_bound (its ablation): from each seed's
# ppo_mc5km_rays_geodesic_stage9_more final weights, 1 M agent-steps more at the ninth stage's
# settings (collision and bounds exit -200, a step closer than 15 m to an obstacle -30,
# geodesic_margin 10 m) on monte_carlo_5km's generator drawn from training reset seeds, the
# learning rate falling linearly from 5e-5 to 0, field_stream 10, and no bound loss.
#
# Declared with the bound stage, before either trained, under its rule (in that config), for
# all six training seeds. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage9_more_seedS/model.zip
# (seeds 3-5: baselines/rl/replication/..._seedS for both folders).
algo: ppo
scenario: monte_carlo_5km
scenario_overrides: {rewards: {collision: -200.0, clearance: -30.0, buffer: 15.0}}
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 10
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
geodesic_margin: 10.0
