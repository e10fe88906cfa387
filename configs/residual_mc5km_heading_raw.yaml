# residual_mc5km_heading_quiet with PPO on the raw GAE advantages (normalize_advantage: false,
# docs/training.md "Raw advantages"). One change; residual_mc5km_heading_quiet is its ablation
# row. Declared after every earlier residual's development rows (the swarm raw-advantage recipes'
# included) and before any field was flown with it. Why: on the swarm fields the raw advantages
# with sigma 0.05 were the first residual recipe that kept its base's successes (59, 60, 59 of 60)
# and stopped throwing UAVs into obstacles, though it improved nothing. Here the charge it
# answers to is dense: every radian of heading change costs -20 on every step, so what a
# correction does to the heading shows in the advantages of every step, not only in rare passes.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it (its ablation's rule; the 40 development fields
# of monte_carlo_5km, apf-marl eval ... --split development): fly the three seeds on the 300 test
# fields only if every seed keeps at least 39 of the negotiated APF's 40 safe successes and at
# least two seeds lower the heading change on the fields both solve with a paired 95 % CI below
# zero.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {heading: -20.0}}
residual: negotiated_apf
alpha: 0.2
residual_gate: [20.0, 80.0]
timesteps: 500000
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
