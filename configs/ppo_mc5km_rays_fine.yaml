# ppo_mc5km_rays's first 1 M agent-steps again, with a checkpoint every 100 k (declared before
# training, not a baseline). Same seeds, settings and fields, so the runs retrace ppo_mc5km_rays's
# own weights (its seed 0's 500 k checkpoint was remade bit for bit); only the checkpoints are
# denser. Aim: ppo_mc5km_rays_devsel chose among 0.5, 1, 1.5 and 2 M agent-steps, and its best
# pick (seed 0 at 0.5 M: 76.3 % on the test fields) sat where the training success peaks, near
# 0.6 M; a finer grid around the peak may find such a policy for the other seeds.
# Rule, fixed before any field is flown with it: fly every checkpoint from 0.2 to 1 M agent-steps
# on the 40 development fields (0.5 and 1 M are ppo_mc5km_rays's own, already flown), keep per seed
# the one with the most safe successes (apf-marl select --checkpoints-only, the later on a tie),
# and fly the kept ones on the 300 test fields only if they total more than
# ppo_mc5km_rays_devsel's 87 of 120 on those development fields.
algo: ppo
scenario: train_fields_2km
timesteps: 1000000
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
log_std_init: -0.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
