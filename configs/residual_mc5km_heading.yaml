# Residual PPO on the negotiated APF for one UAV with the residual gate, turning charged per
# radian: declared before training, not a baseline until its rule below is met. Aim: the
# negotiated APF's heading change (6.97 rad a mission on the test fields, against IM-APF's 4.18).
# What the development fields showed (12 of them, the negotiated APF alone): 34.8 of its 64.5 rad
# of heading change accrue farther than 80 m from every obstacle and the floor, and 16.5 more
# between 40 and 80 m, as a weave of small turns that cancel (mission 11: 7.5 rad turned in free
# flight for 0.55 rad net, 767 changes of turn direction). residual_gated_mc5km_smooth charged the
# squared command (control -1.0), which a weave of small turns barely pays, and its seeds turned
# more. One change against it: the charge is rewards.heading -20 per radian of heading change
# (the heading_change metric itself, small turns as much as large ones) on train_fields_2km, not
# control -1.0 on train_fields_2km_smooth. The gate [20, 80] keeps the negotiated APF flying
# alone near anything it could hit. residual_gated_mc5km_smooth is its ablation row.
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
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
