# The ablation row of residual_mc5km_energy: the same speed-only residual on the negotiated APF,
# trained on the same fields with the same settings and seeds, without the energy charge
# (energy_reward 0). Declared with it, before any field was flown with either. What it tells:
# whether an energy change of residual_mc5km_energy comes from the charge or from any speed
# residual trained on these rewards.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule: none of its own (an ablation row, never flown on the test fields unless
# residual_mc5km_energy is); it flies the same 160 development fields beside it.
algo: ppo
scenario: train_fields_2km
residual: negotiated_apf
alpha: 0.2
residual_channels: [speed]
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
