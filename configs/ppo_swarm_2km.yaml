# The swarm recipe configs/ppo_swarm_mc5km.yaml replaced, kept as its ablation row: PPO from
# scratch, one policy shared by every UAV, scored on monte_carlo_5km_swarm's test fields. Trained on
# train_swarm_2km (8 UAVs crossing in smaller, denser fields; rewards that charge every step
# inside L_safe of an obstacle or a UAV; docs/training.md), with reset seeds of the training
# range, disjoint from every evaluation field (apf_marl.training.splits), without the bounds
# block. baselines/rl/ppo_swarm_2km_seed{0,1,2} are seeds 0, 1, 2 of it.
algo: ppo
scenario: train_swarm_2km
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
