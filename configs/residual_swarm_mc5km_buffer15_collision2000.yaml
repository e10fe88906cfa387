# residual_swarm_mc5km_buffer15 with a collision (an obstacle, another UAV or the bounds) charged
# -2000, not -200. One change; residual_swarm_mc5km_buffer15 is its ablation row,
# residual_swarm_mc5km_buffer15_quiet_collision2000 its twin (the same change on the other starting sigma).
# Declared with its twin after the buffer15 recipes' development rows, the charged and
# raw-advantage recipes' first development rows and the probe of the three-slot models flown on
# two, and before either trained. Why: the buffer15 recipes charge -10 for every step closer than
# 15 m to an obstacle, and a collision ends the UAV's episode for -200. So once a UAV is inside
# the buffer with more than about twenty steps of it ahead (the base's closest passes stay inside
# L_safe alone for 49-83 steps), ending the episode on the obstacle costs less than flying on past
# it: the return rewards the crash. At gamma 0.99 a stay in the buffer can cost at most
# 10 / (1 - 0.99) = 1000 discounted, so a collision at -2000 always costs more than any stay.
# The residuals' obstacle hits (1 to 20 UAVs a model on the development fields, the base none)
# are what this is aimed at.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with either: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes; the
# negotiated APF has 55 and 60). If both pass, only the one with more safe successes flies the
# 100 test fields at N = 8 (on a tie: the quiet one), scored on safe success, McNemar against the
# negotiated APF on the same fields. Otherwise no test field is flown.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {buffer: 15.0, clearance: -10.0, separation: -3.0, collision: -2000.0}}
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
net_arch: [128, 128]
bounds_features: true
surface_features: true
