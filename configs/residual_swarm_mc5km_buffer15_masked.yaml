# residual_swarm_mc5km_buffer15 with the padding slots left out of PPO's losses (mask_padding,
# docs/training.md "The VecEnv adapters"). One change; residual_swarm_mc5km_buffer15 is its
# ablation row. Declared after the first 46 development fields' rows of the buffer15 recipes
# and the first 17 of the warm-up recipe (all below their base controller's safe successes) and
# before any field was flown with it. What the warm-up run showed (seed 0's log): with the actor
# frozen, the base with sigma 0.22 noise kept a training success of 1.00 for 200 k agent-steps
# and the critic's explained variance reached 0.995; once the actor trained, success fell to
# 0.86-0.96 at a KL of about 0.005 per update. So neither the noise nor an untrained critic
# explains the decline. Our reading: a UAV that has ended keeps its slot as padding until its
# world resets (observation 0, action ignored), those samples' advantages are normalised with
# the real ones and pushed through the shared weights, and the residual's output drifts away from
# zero by gradient noise, which a good base can only lose by.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes). Of
# the four recipes that pass it, only the one with the most safe successes flies the 100 test
# fields at N = 8 (on a tie: this one).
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
mask_padding: true
net_arch: [128, 128]
bounds_features: true
surface_features: true
