# A tenth stage for the geodesic recipe that lets the policy learn to slow down: from each seed's
# ppo_mc5km_rays_geodesic_stage9_more final weights, 1 M agent-steps more on monte_carlo_5km's own
# generator (training reset seeds only, training fields of its own: field_stream 10) at the ninth
# stage's settings (a collision or a bounds exit -200, a step closer than 15 m to an obstacle -30,
# geodesic_margin 10 m, the learning rate falling linearly from 5e-5 to 0), with one change:
# bound_loss 1.0, a charge of 1.0 * sum over the three channels of max(0, |mean| - 1.1)^2 on the
# policy's mean action (rl_games' bound loss; apf_marl/training/bound_loss.py). Its twin,
# ppo_mc5km_rays_geodesic_stage10_more (the same without the charge), is its ablation row,
# declared with it under the same rule.
# Why: on development fields 1001-1002 the six ninth-stage seeds hold the mean of their speed
# channel near +2 (median 1.88-2.27) with sigma 0.26-0.33, so 94-99 % of PPO's samples fly v_max
# and the deterministic policy flies v_max in 96-99.8 % of its steps, also within 30 m of an
# obstacle. The missions it loses inside L_safe (development fields 1000-1159: seed 0 at fields
# 1010, 1043, 1055, 1061, 1080, 1094, 1035) are corners taken at 20 m/s at the turn-rate limit
# (28.6 deg/s, a 40 m turn radius), the turn starting when the clearance is already near 11 m.
# The negotiated APF slows there (11.8 m/s on average within 30 m of an obstacle on fields 1043
# and 1010). A mean beyond the bound flies the bound in nearly every sample, so PPO sees almost no
# other speed and cannot learn to slow; the charge holds the mean within reach of the bound.
#
# Declared before it trained, for all six training seeds (0-2 and the replication's 3-5). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage9_more_seedS/model.zip
# (seeds 3-5: under baselines/rl/replication/ for both folders).
# Rule, fixed before any field is flown with either stage: the ninth stage's and both tenth
# stages' six final models fly development fields 1160-1319 (apf-marl eval --scenario
# monte_carlo_5km --split development --first-episode 1160 --episodes 160), which nothing has
# flown. This stage flies the 300 test fields and 300 fields of master seed 6000 (which nothing
# has flown) if its six seeds have more safe successes there than both the ninth stage's and its
# twin's. The twin flies them if it has more than both the ninth stage and this stage. Otherwise
# no test field is flown with either. The target "within 5 points of the negotiated APF" is then
# judged on the six seeds' IQM on the 300 test fields.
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
bound_loss: 1.0
net_arch: [128, 128]
bounds_features: true
surface_features: true
progress_reward: geodesic
geodesic_margin: 10.0
