# Plain PPO on seed 000's Monte Carlo fields, from scratch (no base controller): the
# learned baseline beside the APFs. Training fields come from the training seed range,
# disjoint from every evaluation field (apf_marl.training.splits).
algo: ppo
scenario: monte_carlo_5km
timesteps: 200000
seed: 0
n_envs: 2
checkpoint_every: 25000
learning_rate: 0.0003
n_steps: 1024
batch_size: 256
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -0.5
net_arch: [64, 64]
