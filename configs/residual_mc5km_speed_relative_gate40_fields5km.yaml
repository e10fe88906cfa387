# residual_mc5km_speed_relative_gate40 trained on the fields it is scored on: monte_carlo_5km's own
# generator (5000 m x 5000 m, 20-40 cylinders and one large U-shape, 6000 steps), drawn only from
# training reset seeds (apf_marl.training.splits), with train_fields_2km's rewards (a collision
# -200, a step inside L_safe -1). One change, the training fields; residual_mc5km_speed_relative_gate40
# (seeds 0-2, and its replication _energy, seeds 3-5) is its ablation row. Declared after those
# runs' 160 development fields and before any of these seeds trained. What those fields showed:
# six seeds of that recipe lowered the energy or the heading change with intervals below zero on
# two seeds of three, but in each run one seed lost one or two missions more than its rule allows,
# all of them long missions where the residual, which mostly raises the base's speed where the
# base brakes, missed a turn and took another way round (development field 40, seed 4: 600 s
# against the base's 380 s) or stalled in the U-shape. The 2 km training fields are a third of a
# mission long and seldom hold such detours; these fields hold them. Flown with its speed limit
# changed by 2 % either way, the negotiated APF itself loses development field 28, one of those
# fields, so one loss a seed is the base's own fragility.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS  (S = 0, 1, 2)
#
# Rule, fixed before any of these seeds trained. The first 360 development fields of
# monte_carlo_5km are flown (apf-marl eval ... --episodes 360 --split development); the rule is
# judged on fields 200-359 only, which no controller, rule or diagnosis of this project has flown
# (fields 0-199 are reported beside it, not counted). Fly the three seeds on the 300 test fields
# only if every seed keeps at least the negotiated APF's safe successes on fields 200-359 less one,
# and at least two seeds lower the energy on the fields both solve with a paired 95 % CI below
# zero. The named metric is energy (heading change is reported beside it, not counted). On the
# test fields the target is met for a seed whose energy falls with a paired 95 % CI below zero and
# whose safe successes are not significantly fewer (McNemar, 5 %).
algo: ppo
scenario: monte_carlo_5km
scenario_overrides: {rewards: {collision: -200.0, clearance: -1.0}}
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
