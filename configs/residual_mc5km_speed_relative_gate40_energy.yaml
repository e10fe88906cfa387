# residual_mc5km_speed_relative_gate40 again, trained with three new seeds (3, 4, 5), under a rule
# that names energy. No setting changes: this is a replication of a finding, declared after
# residual_mc5km_speed_relative_gate40's 160 development fields and before any of these seeds
# trained. What those fields showed: every seed kept its base's missions within one (159, 158,
# 158 of 159) and two of three lowered the energy with a paired 95 % CI below zero (-0.48 and
# -0.62 kJ; seed 0 -0.30 [-0.59, +0.15]), 4-5 s sooner, but the heading change the rule named fell
# significantly for one seed only. Energy was not what that rule named, so seeds 0-2 prove
# nothing about it; fresh seeds, scored on the same development fields, and then the test
# fields, can. residual_mc5km_speed_relative_gate40 (seeds 0-2) is its ablation row only in the
# sense that it is the same recipe; the negotiated APF and the scripted speed cap are the rows to
# beat.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS  (S = 3, 4, 5)
#
# Rule, fixed before any of these seeds trained (the first 160 development fields of
# monte_carlo_5km, apf-marl eval ... --episodes 160 --split development): fly the three seeds on
# the 300 test fields only if every seed keeps at least the negotiated APF's safe successes less
# one and at least two seeds lower the energy on the fields both solve with a paired 95 % CI
# below zero. The named metric is energy (heading change is reported beside it, not counted). On
# the test fields the target is met for a seed whose energy falls with a paired 95 % CI below
# zero and whose safe successes are not significantly fewer (McNemar, 5 %).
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
