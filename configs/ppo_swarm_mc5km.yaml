# PPO from scratch for swarms: one policy shared by every UAV, the learned baseline beside the
# APFs on monte_carlo_5km_swarm's test fields (N = 8; scored at N = 4 and 16 too). Trained on
# train_swarm_5km (the test fields' own generator, training reset seeds only, disjoint from every
# evaluation field: apf_marl.training.splits; rewards that charge every step inside L_safe of an
# obstacle or a UAV) with the bounds block in the policy's inputs (docs/training.md).
# baselines/rl trains seeds 0, 1 and 2 of it (make rl-baselines). The other settings are
# ppo_mc5km's, with 8 worlds of 8 UAVs (64 slots) and 128-step rollouts: the same 8,192
# agent-steps an update. configs/ppo_swarm_2km.yaml is the recipe it replaced (an ablation row).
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
