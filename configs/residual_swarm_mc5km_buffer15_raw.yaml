# residual_swarm_mc5km_buffer15 with PPO on the raw GAE advantages (normalize_advantage: false,
# docs/training.md "Raw advantages"). One change; residual_swarm_mc5km_buffer15 is its ablation
# row, residual_swarm_mc5km_buffer15_quiet_raw its twin (the same change on the other starting sigma).
# Declared with its twin after the buffer15 recipes' development rows, the charged recipes' first
# development rows and the probe of the three-slot models flown on two, and before either trained.
# Why: every swarm residual so far lost safe successes to its base as it trained, with a fitted
# critic (explained variance 0.99), the padding masked or not, and with an L1 charge on its output.
# The base already succeeds on nearly every training mission, so nearly every advantage is small
# and noise; SB3 scales each minibatch's advantages to unit variance, which makes that noise the
# size of a signal. Raw, an update is as large as the advantages are, and the steps that cost
# something (inside the 15 m buffer, -10) drive it.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with either: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes; the
# negotiated APF has 55 and 60). If both pass, only the one with more safe successes flies the
# 100 test fields at N = 8 (on a tie: the quiet one), scored on safe success, McNemar against the
# negotiated APF on the same fields. Otherwise no test field is flown.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {buffer: 15.0, clearance: -10.0, separation: -3.0}}
residual: negotiated_apf
alpha: 0.2
timesteps: 1000000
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
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
