# residual_mc5km_speed_relative with the residual gate moved out: the correction fades from full
# authority at 120 m from the nearest obstacle, wall, floor or ceiling to none at 40 m, not from
# 80 m to 20 m. One change; residual_mc5km_speed_relative is its ablation row. Declared after its
# 160 development fields and before any field was flown with it. What those showed: no stalls
# (the relative correction removed them), heading change -0.87 [-1.35, -0.41] and -0.66 [-1.10,
# -0.20] rad for seeds 0 and 2 with energy -0.92 and -0.69 kJ and 4-6 s less time, but 158, 157
# and 158 safe successes against the base's 159: seed 1 missed the rule by one mission. Every
# seed times out on development field 40 and seed 1 also on field 28, each ending about 15 m
# from an obstacle, where the base, having been braked on the way in, cannot turn out. A wider
# gate leaves the approach to an obstacle to the base alone, while the heading change this
# residual removes accrues mostly in free flight (more than half of the base's farther than 80 m
# from anything, residual_mc5km_heading's diagnosis).
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it (the first 160 development fields of
# monte_carlo_5km, apf-marl eval ... --episodes 160 --split development): fly the three seeds on
# the 300 test fields only if every seed keeps at least the negotiated APF's safe successes less
# one and at least two seeds lower the heading change on the fields both solve with a paired
# 95 % CI below zero. The named metric is heading change (energy is reported beside it, not
# counted). On the test fields the target is met for a seed whose heading change falls with a
# paired 95 % CI below zero and whose safe successes are not significantly fewer (McNemar, 5 %).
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
