# PPO from scratch with a learning rate that falls linearly to 0 over the run (declared before
# training, not a baseline). Everything else is ppo_mc5km_rays's: training fields, rewards, inputs
# (bounds and surface blocks), PPO settings, 2 M agent-steps, seeds 0, 1 and 2.
# Aim: ppo_mc5km_rays's policies change a lot from one PPO update to the next (its seed 1 moved
# 65.3 -> 60.3 % on the test fields over its last update; the LSTM's seed 2 went 0 -> 15 of 40
# development fields in one), so the final model is a draw from a wide spread. Small last updates
# should make the final model and its last checkpoint agree.
# Rule, fixed before any field is flown with it: fly the three final models on the 300 test
# fields only if their mean safe success on the 40 development fields beats ppo_mc5km_rays's
# 57.5 % (50.0, 70.0, 52.5). Measured beside it: how often the 1.5 M checkpoint and the final
# model disagree on those fields, against ppo_mc5km_rays's.
algo: ppo
scenario: train_fields_2km
timesteps: 2000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0003
learning_rate_schedule: linear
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
