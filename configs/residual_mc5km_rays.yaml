# Residual PPO on the negotiated APF for one UAV, declared before training: the policy reads
# ppo_mc5km_rays's inputs (the bounds and surface blocks, with the base command appended) and
# adds α·r to the negotiated APF's [v, ω, μ]. Aim: shorter paths and less energy than its base
# controller (the negotiated APF flies 250 m further than IM-APF on the test fields) without
# losing safe success. Same training fields and rewards as ppo_mc5km (train_fields_2km), α 0.2
# and a quiet start (σ 0.22), 500 k agent-steps. Not a baseline: on 40 development fields its
# three seeds lost safe success and used more energy (baselines/rl/INTRO.md), so it was never
# flown on a test field.
algo: ppo
scenario: train_fields_2km
residual: negotiated_apf
alpha: 0.2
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
