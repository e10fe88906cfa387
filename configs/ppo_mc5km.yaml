# PPO from scratch (no base controller), the learned baseline beside the APFs on
# monte_carlo_5km's test fields. Trained on train_fields_2km (smaller, denser fields of the same
# obstacles, rewards that charge every step inside L_safe; docs/training.md), with reset seeds
# of the training range, disjoint from every evaluation field (apf_marl.training.splits).
# baselines/rl trains seeds 0, 1 and 2 of it: to 2 M agent-steps (--timesteps 2000000), then
# resumed to these 5 M (make rl-baselines).
algo: ppo
scenario: train_fields_2km
timesteps: 5000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -0.5
net_arch: [128, 128]
