# residual_mc5km_speed_relative_gate40 flown as an ensemble of three training seeds: the residual
# output r is the mean of three seeds' policy means, then combined with the base as one policy's
# (the flown spec residual:A/model.zip[ensemble=B/model.zip+C/model.zip], docs/training.md). No
# training setting changes: this file trains seeds 6, 7, 8 of the same recipe, and the ensembles
# are {0, 1, 2} (residual_mc5km_speed_relative_gate40), {3, 4, 5} (its replication _energy) and
# {6, 7, 8} (this file). Each seed alone is the ablation row. Declared after those seeds' first 160
# development fields, and after residual_mc5km_speed_relative_gate40_fields5km's fields 0-359, and
# before seeds 6-8 trained or any ensemble flew. What those showed: over twelve seeds of the
# relative speed residual, most lower the energy with a paired interval below zero, and the
# missions a seed loses are different fields for different seeds (fields 28, 40, 45 on 0-159;
# 207, 255, 323, 342 on 200-359), where the base itself, flown with its speed limit changed by
# 2 %, loses one of them. What the seeds share is the correction; what they do not share are the
# missions each loses, which a mean of their outputs may keep.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS  (S = 6, 7, 8)
#
# Rule, fixed before seeds 6-8 trained and before any ensemble flew. The development fields
# 360-519 of monte_carlo_5km, which no controller of this project has flown (apf-marl eval ...
# --split development --first-episode 360 --episodes 160), with the base, the three ensembles and
# the nine seeds alone (these reported, not counted). Fly the three ensembles on the 300 test fields
# only if every ensemble keeps at least the negotiated APF's safe successes less one, and at least
# two ensembles lower the energy on the fields both solve with a paired 95 % CI below zero. The
# named metric is energy (heading change is reported beside it, not counted). On the test fields
# the target is met for an ensemble whose energy falls with a paired 95 % CI below zero and whose
# safe successes are not significantly fewer (McNemar, 5 %).
algo: ppo
scenario: train_fields_2km
residual: negotiated_apf
alpha: 0.2
residual_channels: [speed]
residual_speed: relative
residual_gate: [40.0, 120.0]
timesteps: 1000000
seed: 0
n_envs: 32
checkpoint_every: 250000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
