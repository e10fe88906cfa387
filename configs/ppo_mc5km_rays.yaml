# PPO from scratch with the surface features: ppo_mc5km's recipe (same training fields, rewards,
# network and budget of 2 M agent-steps) plus two optional input blocks (docs/training.md):
# the field's bounds and the surface block (13 range rays and each obstacle slot's closest
# surface point, in the heading frame). ppo_mc5km, trained on the raw slot geometry, is its
# ablation row in baselines/rl. baselines/rl trains seeds 0, 1 and 2 of it (make rl-baselines).
algo: ppo
scenario: train_fields_2km
timesteps: 2000000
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
bounds_features: true
surface_features: true
