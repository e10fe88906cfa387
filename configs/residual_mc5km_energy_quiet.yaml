# residual_mc5km_energy with quieter exploration: log std -3.0 (sigma 0.05), not -1.5 (sigma 0.22).
# One change; residual_mc5km_energy is its ablation row. Declared after residual_mc5km_energy's
# 160 development fields and before any field was flown with it. What those fields showed: every
# seed flew slower than the range speed (time to goal +3, +70, +94 s of 329), spent more energy
# (+0.19, +3.5, +3.7 kJ) and stalled in front of obstacles (148, 141, 150 safe successes of the
# base's 159). Our reading: the exploration noise is billed too. A speed that jumps by sigma_v a
# step (alpha 0.2 x sigma x 10 m/s) pays the positive kinetic-energy rate, on average
# m v sigma_a / sqrt(2 pi) with sigma_a = sqrt(2) sigma_v / dt, which grows with v. In training
# that moves the best one-step speed from P'(v) = e* to P'(v) = e* - m sigma_a / sqrt(2 pi): about
# 13.6 m/s at sigma 0.22, below which the residual cannot hold the UAV where the base slows, and
# about 17.3 m/s at sigma 0.05, 0.4 % above the least energy per metre and 0.6 % below 20 m/s.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it (the first 160 development fields of
# monte_carlo_5km, apf-marl eval ... --episodes 160 --split development): fly the three seeds on
# the 300 test fields only if every seed keeps at least the negotiated APF's safe successes less
# one and at least two seeds lower the energy on the fields both solve with a paired 95 % CI
# below zero. On the test fields the target is met for a seed whose energy falls with a paired
# 95 % CI below zero and whose safe successes are not significantly fewer (McNemar, 5 %).
algo: ppo
scenario: train_fields_2km
residual: negotiated_apf
alpha: 0.2
residual_channels: [speed]
residual_gate: [20.0, 80.0]
energy_reward: -56.64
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
log_std_init: -3.0
net_arch: [128, 128]
bounds_features: true
surface_features: true
