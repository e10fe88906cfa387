# PPO from scratch for swarms with the surface features: ppo_swarm_mc5km's recipe (same training
# fields, rewards, network and 3 M agent-steps) plus the surface block (13 range rays and each
# obstacle slot's closest surface point; docs/training.md). Declared after the single-UAV
# policy with that block reached 50-70 % safe success on 40 development fields (the raw-slot
# ppo_mc5km: 35 % for its best seed; T-APF 50 %), before any swarm field was flown with it.
# ppo_swarm_mc5km is its ablation row. baselines/rl trains seeds 0, 1 and 2 of it.
algo: ppo
scenario: train_swarm_5km
timesteps: 3000000
seed: 0
n_envs: 8
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 128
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
