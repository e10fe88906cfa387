# PPO from scratch charged for flying faster than it can turn away: ppo_mc5km_rays_geodesic's
# recipe (same training fields, inputs, network, PPO settings, 2 M agent-steps) with one change,
# rewards.overspeed: -2 (docs/env.md "Rewards"): a step pays 2 * max(0, v - omega_max * (d - L_safe))
# / v_max, d the nearest obstacle surface. With omega_max = 0.5 rad/s the tightest turn at v has
# radius 2v, so at 30 m the UAV may fly 10 m/s uncharged, and at 20 m/s within 30 m a step's
# charge (1 at 30 m, 2 at L_safe) cancels or outweighs its progress. ppo_mc5km_rays_geodesic, the
# same training seeds, is its ablation row.
# Why: every seed of the curriculum flies v_max in 96-99.8 % of its steps, corners included, and
# its losses inside L_safe are corners taken at 20 m/s at the turn-rate limit; the negotiated APF
# slows to about 12 m/s within 30 m of obstacles. The bound loss kept the speed channel movable
# but did not teach where to slow; this charge says where, and is stopped by slowing, not only by
# keeping out of a zone (as rewards.clearance is).
#
# Declared before it trained, for training seeds 0-5 (3-5 under baselines/rl/replication/). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
# Rule, fixed before any field is flown with it: its six final models fly development fields
# 1320-1399 (apf-marl eval --scenario monte_carlo_5km --split development --first-episode 1320
# --episodes 80), where ppo_mc5km_rays_geodesic's six flew 301 safe successes of 480 (committed in
# baselines/rl/ppo_mc5km_rays_geodesic_bound_dev). It flies the 300 test fields if its six seeds
# have more than those 301. Otherwise no test field is flown with it.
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
progress_reward: geodesic
