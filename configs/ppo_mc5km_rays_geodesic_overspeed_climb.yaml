# ppo_mc5km_rays_geodesic_overspeed with one change, progress_reward: geodesic_climb (docs/training.md
# "The climb bound"): the geodesic progress costs the altitude left to the goal at the steepest
# flight-path angle. ppo_mc5km_rays_geodesic_overspeed, the same training seeds, is its ablation row.
# Why: on development fields 1320-1399 the overspeed recipe passed its rule (378 against 301 safe
# of 480) and its inside-L_safe successes fell from 51 to 14, but its stalls near the goal rose
# from 27 to 56. Replayed on field 1321, seed 1 stops dead 39.7 m from its goal and 35 m below it,
# 336 m from any obstacle, commanding the lowest speed: the goal asks for a climb that the plain
# geodesic progress does not pay for. On the dearer-L_safe recipe the climb bound cut such stalls
# from 49 to 18.
#
# Declared before it trained, for training seeds 0-5 (3-5 under baselines/rl/replication/). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
# Rule, fixed before any field is flown with it: its six final models fly development fields
# 1320-1399 (apf-marl eval --scenario monte_carlo_5km --split development --first-episode 1320
# --episodes 80), where ppo_mc5km_rays_geodesic_overspeed's six flew 378 safe successes of 480
# (baselines/rl/ppo_mc5km_rays_geodesic_overspeed_dev). It flies the 300 test fields if its six
# seeds have more than those 378. Otherwise no test field is flown with it.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {overspeed: -2.0}}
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
