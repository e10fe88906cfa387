# residual_mc5km_heading_raw trained on: from each seed's final weights, 1 M agent-steps more with
# the same settings on training fields of their own (field_stream 1). One change (more training);
# residual_mc5km_heading_raw is its ablation row. Declared after that recipe's development rows
# (all three seeds lowered the heading change, by 0.76, 0.11 and 0.51 rad, none with an
# interval below zero) and before it trained.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/residual_mc5km_heading_raw_seedS/model.zip
#
# Rule, fixed before any field is flown with it (the heading recipes' rule; the 40 development
# fields of monte_carlo_5km, apf-marl eval ... --split development): fly the three seeds on the
# 300 test fields only if every seed keeps at least 39 of the negotiated APF's 40 safe successes
# and at least two seeds lower the heading change on the fields both solve with a paired 95 % CI
# below zero. On the test fields the named metric is the heading change against the negotiated
# APF (paired bootstrap 95 % CI on the fields both solve, seed by seed) with safe success beside
# it (McNemar): the residual target counts as met if at least two seeds lower the heading change
# with an interval below zero and no seed loses safe successes with p < 0.05.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {heading: -20.0}}
residual: negotiated_apf
alpha: 0.2
residual_gate: [20.0, 80.0]
timesteps: 1000000
field_stream: 1
seed: 0
n_envs: 32
checkpoint_every: 100000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
normalize_advantage: false
log_std_init: -3.0
net_arch: [128, 128]
bounds_features: true
surface_features: true
