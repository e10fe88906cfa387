# residual_swarm_mc5km_buffer15_quiet_raw trained on: from each seed's final weights, 2 M
# agent-steps more with the same settings on training fields of their own (field_stream 1). One
# change (more training); residual_swarm_mc5km_buffer15_quiet_raw is its ablation row. Declared
# after that recipe's development rows and before it trained. Why: it is the one swarm residual
# that kept its base's successes (59, 60, 59 of 60) and threw no UAV out of the field, with 2 of
# 1,440 UAVs on an obstacle; its training success did not fall (0.96, 1.00, 1.00 over the last
# ten updates), so more of the same training may let the buffer's charge shape a correction
# where 1 M agent-steps only perturbed the base.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/residual_swarm_mc5km_buffer15_quiet_raw_seedS/model.zip
#
# Rule, fixed before any field is flown with it: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes; the
# negotiated APF has 55 and 60). If it passes it flies the 100 test fields at N = 8, scored on
# safe success, McNemar against the negotiated APF on the same fields. Otherwise no test field is
# flown.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {buffer: 15.0, clearance: -10.0, separation: -3.0}}
residual: negotiated_apf
alpha: 0.2
timesteps: 2000000
field_stream: 1
seed: 0
n_envs: 8
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 128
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
