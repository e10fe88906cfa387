# residual_mc5km_energy_uncharged with its speed correction in proportion to the base's speed
# (residual_speed: relative, v' = v (1 + alpha r), docs/training.md "Residual RL"), not added to
# it. One change; residual_mc5km_energy_uncharged is its ablation row. Declared after the 160
# development fields of the energy recipes and their uncharged twin, before any field was flown
# with it. What those fields showed: the uncharged speed residual turned less than its base on
# the missions both solve (heading change -0.57, -0.59, -0.76 rad, each 95 % CI below zero;
# energy -0.31, -0.41, -0.40 kJ) but lost 6, 14 and 16 safe successes, nearly all stalls about
# 15 m from an obstacle, as every sigma-0.22 speed residual did. Replayed (development field 40,
# seed 2): the negotiated APF slows to 1 m/s in a hard turn (speed command -0.9), the residual
# adds -0.6 x alpha 0.2 and the command clips to 0 m/s; the kinematic base then commands the same
# from the same state, so the UAV holds still to the time limit. A relative correction scales a
# 1 m/s command by at most 20 %, so that fixed point is gone, while at cruise it reaches the same
# +-2 m/s (a project addition with a switch; this and its ablation are the rows).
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
residual_gate: [20.0, 80.0]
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
