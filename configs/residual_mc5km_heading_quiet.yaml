# residual_mc5km_heading with a quieter start: log σ -3.0 (σ 0.05), not -1.5 (σ 0.22).
# Declared after residual_mc5km_heading's development rows and before any field was flown with
# it. What those rows showed: heading change rose for every seed (+0.62, +1.10, +1.30 rad on the
# fields both solve) while training barely moved (σ 0.22 -> 0.20, training success 0.87-0.95).
# Our reading: at σ 0.22 the exploration noise alone turns the UAV by several radians a mission,
# which the charge bills, so the signal from damping the base's weave is lost in it. One change;
# residual_mc5km_heading is its ablation row.
#
# Rule, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development): fly the three seeds on the 300 test fields only if
# every seed keeps at least 39 of the negotiated APF's 40 safe successes and at least two seeds
# lower the heading change on the fields both solve with a paired 95 % CI below zero.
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
log_std_init: -3.0
net_arch: [128, 128]
bounds_features: true
surface_features: true
