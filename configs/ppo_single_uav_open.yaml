# PPO on the open-air sanity scenario (the learning test of tests/test_training.py uses these).
algo: ppo
scenario: single_uav_open
timesteps: 30000
seed: 0
n_envs: 8
checkpoint_every: 10000
learning_rate: 0.001
n_steps: 128
batch_size: 256
log_std_init: -0.5
