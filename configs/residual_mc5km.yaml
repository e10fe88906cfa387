# Residual PPO on seed 000's Monte Carlo fields: a learned correction r on the negotiated APF,
# clip(base + alpha * r) on [v, omega, mu] (apf_marl.training.residual). Training fields come
# from the training seed range, disjoint from every evaluation field (apf_marl.training.splits).
algo: ppo
scenario: monte_carlo_5km
residual: negotiated_apf
alpha: 0.5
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
log_std_init: -1.5         # sigma = 0.22: the residual starts as a small perturbation of the APF
net_arch: [64, 64]
