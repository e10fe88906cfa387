# residual_swarm_mc5km_buffer15 with a critic warm-up: the first 200 k of its 1 M agent-steps
# train the value function alone (critic_warmup, docs/training.md "Critic warm-up"). One change;
# residual_swarm_mc5km_buffer15 is its ablation row.
# Declared after the two buffer15 recipes trained and before any field was flown with any of
# them. What their training curves showed: the mean episode reward of 5 of the 6 seeds fell from
# the first ten updates to the last ten (1,926 -> 1,827 at sigma 0.22, seed 0; 1,940 -> 1,874 at
# sigma 0.05, seed 2) and the training success from 1.00 to 0.93-0.98, so the correction moved
# away from zero and made the base worse at the very objective it was trained on. Our reading:
# a residual starts where its base is already good and its critic is not, and the first updates
# follow the untrained critic's advantages (the cold start of residual RL).
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes).
# Of the three recipes that pass it, only the one with the most safe successes flies the 100
# test fields at N = 8 (on a tie: this one, then the quiet one).
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {buffer: 15.0, clearance: -10.0, separation: -3.0}}
residual: negotiated_apf
alpha: 0.2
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
critic_warmup: 200000
net_arch: [128, 128]
bounds_features: true
surface_features: true
