# residual_mc5km_heading_quiet with five times the authority at the same command noise: alpha
# 1.0, not 0.2, and log sigma -4.6 (sigma 0.01), so that alpha * sigma stays 0.01 as there.
# Declared after residual_mc5km_heading_sde's development rows and before any field was flown
# with it. Why: the weave those rows traced is a kick of one step at the full turn command
# (0.05 rad at 0.5 rad/s) each time the predicted path grazes an L_safe zone 200-245 m ahead,
# then a slow return. At alpha 0.2 a residual can cancel at most a fifth of such a kick, however
# well it learns; at 1.0 it can cancel all of it, and the gate [20, 80] still hands control to
# the negotiated APF near anything it could hit. One change in kind (the residual's authority,
# with its exploration held where it was); residual_mc5km_heading_quiet is its ablation row.
#
# Rule, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development): fly the three seeds on the 300 test fields only if
# every seed keeps at least 39 of the negotiated APF's 40 safe successes and at least two seeds
# lower the heading change on the fields both solve with a paired 95 % CI below zero.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {heading: -20.0}}
residual: negotiated_apf
alpha: 1.0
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
log_std_init: -4.6
net_arch: [128, 128]
bounds_features: true
surface_features: true
