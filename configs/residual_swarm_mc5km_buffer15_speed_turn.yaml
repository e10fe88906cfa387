# residual_swarm_mc5km_buffer15 with the climb slot left to the base: the residual corrects v
# and omega only (residual_channels, docs/training.md "Residual channels"). One change;
# residual_swarm_mc5km_buffer15 is its ablation row. Declared after the development rows of the
# four buffer15 recipes and a probe on the first 20 development fields (N = 8): flown with their
# climb residual set to 0, the masked seed 1 model brought 160 of 160 UAVs home with 20 safe
# successes (as trained: 132 and 6, 25 UAVs out of the field) and the warm-up seed 0 model 148
# and 10 (as trained: 112 and 2, 38 out); the base: 160 and 19. Those UAVs had left the field
# through the floor. A bias on mu integrates into a change of altitude over a 5 km mission.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes).
# If it passes, its three final models fly the 100 test fields at N = 8, 4 and 16.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {buffer: 15.0, clearance: -10.0, separation: -3.0}}
residual: negotiated_apf
alpha: 0.2
residual_channels: [speed, turn]
timesteps: 1000000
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
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
