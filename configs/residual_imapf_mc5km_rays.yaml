# Residual PPO on IM-APF for one UAV, declared before training: residual_mc5km_rays's recipe (the
# surface block, the base command appended, α 0.2, a quiet start σ 0.22, 500 k agent-steps on
# train_fields_2km) with IM-APF as the base instead of the negotiated APF. Aim: IM-APF's obstacle
# collisions (3 of its 40 development fields end in one; it flies the shortest paths of the APFs),
# a weak point a bounded correction can address without the negotiated APF's detours. Rule, fixed
# before any field was flown with it: flown on the 300 test fields only if every seed's safe
# successes on the 40 development fields are at least IM-APF's (37).
algo: ppo
scenario: train_fields_2km
residual: im_apf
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
