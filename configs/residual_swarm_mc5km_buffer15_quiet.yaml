# residual_swarm_mc5km_buffer15 with a quieter start: log sigma -3.0 (sigma 0.05), not -1.5
# (sigma 0.22). One change; residual_swarm_mc5km_buffer15 is its twin and ablation row. Why: the
# single-UAV residual with sigma 0.05 kept its base's safe successes on every seed where sigma
# 0.22 lost some (residual_mc5km_heading_quiet against residual_mc5km_heading).
#
# Residual PPO for swarms aimed at the negotiated APF's own swarm failure: on the first 60
# development fields of monte_carlo_5km_swarm at N = 8 (delay 0.1 s, no drops) it brings every
# UAV home on all 60 missions but 5 of them come closer than L_safe = 10 m to an obstacle (7.3-9.1
# m, for 4.9-8.3 s), none closer than 20 m to another UAV. So the correction is charged where
# that happens: a step closer than 15 m to an obstacle costs -10 and one closer than 15 m to
# another UAV -3 (rewards.buffer; train_swarm_5km charges -1 inside L_safe), and it reads the
# surface block (13 range rays, each obstacle slot's closest surface point) beside the bounds
# block. No residual gate: the gate takes authority away near obstacles, where this correction
# has to act. residual_swarm_mc5km (alpha 0.2, sigma 0.22, bounds block only, 500 k agent-steps)
# is its ablation row; residual_swarm_mc5km_buffer15_quiet (sigma 0.05 at the start) is its twin.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Declared with its twin before either trained. Rule, fixed before any field is flown with them:
# each recipe's three final models fly the first 60 development fields of monte_carlo_5km_swarm
# with --set generator.n_uavs=8 --set link.delay=0.1 --set link.drop=0.0 --split development
# (the negotiated APF: 55 safe successes, 60 successes). A recipe flies the 100 test fields at
# N = 8 if every seed has at least 56 safe successes and at least 58 successes, and the three
# seeds together more than 170 safe successes (the base's 3 x 55 = 165). If both pass, only the
# one with more safe successes (on a tie, the quiet one). Otherwise no test field is flown.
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
log_std_init: -3.0
net_arch: [128, 128]
bounds_features: true
surface_features: true
