# Residual PPO for swarms: one learned correction r shared by every UAV on top of the negotiated
# APF, clip(base + alpha * r) on [v, omega, mu] (apf_marl.training.residual), trained on
# train_swarm_5km (the swarm test generator on training reset seeds only; rewards that charge
# every step inside L_safe of an obstacle or a UAV) with the bounds block. Aimed at the negotiated
# APF's weak point on the swarm fields: UAVs that pass each other inside L_safe (87 % safe
# success against 97 % success at N = 8). alpha 0.2 and a quiet start (sigma 0.22) as the
# single-UAV residual attempts that lost least (development fields). baselines/rl trains seeds
# 0, 1 and 2 of it (make rl-baselines).
algo: ppo
scenario: train_swarm_5km
residual: negotiated_apf
alpha: 0.2
timesteps: 500000
seed: 0
n_envs: 8
checkpoint_every: 100000
learning_rate: 0.0003
n_steps: 128
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
