# MAPPO for swarms: ppo_swarm_mc5km_rays's recipe (the same training fields, rewards, features,
# network and 3 M agent-steps from scratch) with a centralised critic. The value function reads
# the policy's inputs and every other UAV of the world as it is, nearest first and undelayed
# (MAPPO's agent-specific global state; apf_marl.training.centralised); the actor reads what it
# reads in ppo_swarm_mc5km_rays, so it flies the same way at evaluation. Aim: a value function
# that foresees the crossings the actor can only hear of over the link, for fewer UAVs into each
# other and into the obstacles they swerve toward. ppo_swarm_mc5km_rays (the local critic) is its
# ablation row.
#
# Declared before it trained. Each seed S in 0, 1, 2:
#   apf-marl train --config configs/mappo_swarm_mc5km_rays.yaml --seed S \
#       --out baselines/rl/mappo_swarm_mc5km_rays_seedS
#
# Rule, fixed before any field is flown with it: the three final models fly the 20 development
# fields of monte_carlo_5km_swarm at N = 8 (--set generator.n_uavs=8 --set link.delay=0.1
# --set link.drop=0.0 --episodes 20 --split development: the fields and link of every swarm
# development comparison). They fly the 100 test fields at N = 8, 4 and 16 if their UAVs at the
# goal total more than ppo_swarm_mc5km_rays's 333 of 480 on those fields
# (baselines/rl/ppo_swarm_mc5km_rays_stage2_dev).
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
critic: centralised
