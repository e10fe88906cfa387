# A ninth stage for the geodesic recipe that pays the way round keeping the buffer: from each
# seed's ppo_mc5km_rays_geodesic_stage8_fields5km final weights, 1 M agent-steps more on
# monte_carlo_5km's own generator (training reset seeds only, training fields of its own:
# field_stream 9) at the same charges (a collision or a bounds exit -200, a step closer than 15 m
# to an obstacle -30), the learning rate falling linearly from 5e-5 to 0, with one change:
# geodesic_margin 20 m (was 10 m), so the geodesic progress pays the shortest way round that
# keeps 20 m from every obstacle. Its twin, ppo_mc5km_rays_geodesic_stage9_more (the same at
# 10 m), is its ablation row, declared with it under the same rule.
# Why: on development fields 840-999 the eighth stage's six seeds lost 113 of 960 missions, 68 of
# them successes inside L_safe (seed 0: 34), short and shallow (median 0.9 s inside, closest
# approach 7.5 m; baselines/rl/ppo_mc5km_rays_geodesic_stage8_dev). Φ's own path keeps exactly
# L_safe (10 m) while the buffer charges anything closer than 15 m: progress pays the line the
# charge forbids, and a policy that follows it with a few metres of slack cuts inside L_safe.
# With a 20 m margin the paid line lies outside the buffer. (geodesic_margin 20 from scratch,
# ppo_mc5km_rays_geodesic_margin, raised the successes' closest approach but was inconclusive on
# 40 development fields; this is the same change as a fine-tune, judged on 160 fields x 6 seeds.)
#
# Declared before it trained, for all six training seeds (0-2 and the replication's 3-5). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage8_fields5km_seedS/model.zip
# (seeds 3-5: under baselines/rl/replication/ for both folders).
# Rule, fixed before any field is flown with either stage: the eighth stage's and both ninth
# stages' six final models fly development fields 1000-1159 (apf-marl eval --scenario
# monte_carlo_5km --split development --first-episode 1000 --episodes 160), which nothing has
# flown. This stage flies the 300 test fields (and 300 fields of master seed 5000, which nothing
# has flown, because the insides it aims at were first seen on test fields: the eighth stage's
# seed 0, 57) if its six seeds have more safe successes there than both the eighth stage's and
# its twin's. The twin flies them if it has more than both the eighth stage and this stage.
# Otherwise no test field is flown with either. The target "within 5 points of the negotiated
# APF" is then judged on the six seeds' IQM on the 300 test fields.
algo: ppo
scenario: monte_carlo_5km
scenario_overrides: {rewards: {collision: -200.0, clearance: -30.0, buffer: 15.0}}
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 9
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
geodesic_margin: 20.0
