# A fifth stage for the 20 m collision-course swarm curriculum that charges obstacles more: from
# each seed's ppo_swarm_mc5km_rays_course20_stage4_buffer15 final weights, 1 M agent-steps more
# with a step closer than 15 m to an obstacle charged -10 (the fourth stage: -3) and to another
# UAV -10 (as the fourth), the learning rate falling linearly from 1e-4 to 0, on training fields
# of its own (field_stream 5). The 15 m zone is set with rewards.buffer; the fourth stage set it
# with the training scenario's uav.safe_distance, which charges the same steps
# (tests/test_training.py), and both pin course_distance at 20 m. Its start (the fourth stage's
# final weights) is its ablation row; more training at the fourth stage's charges was not run
# beside it.
# Why: the fourth stage keeps UAV-UAV collisions at zero at N = 8, and what its UAVs now fail on
# is obstacles: on the first 60 swarm development fields at N = 8, 92, 87 and 78 of its 480 UAVs
# a seed hit one. The single-UAV curriculum cut its obstacle failures by raising this charge
# stage by stage (-1, -3, -10, -30).
#
# Declared before it trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_swarm_mc5km_rays_course20_stage4_buffer15_seedS/model.zip
# Rule, fixed before any field is flown with it: its three final models fly the first 60 swarm
# development fields at N = 8 and N = 16 (apf-marl eval --scenario monte_carlo_5km_swarm --set
# generator.n_uavs=N --set link.delay=0.1 --set link.drop=0.0 --episodes 60 --split development),
# where the fourth stage brought 1,118 of 1,440 UAVs home at N = 8 with 0 UAV-UAV collisions, and
# had 6 at N = 16. It flies the test fields at N = 8, 4 and 16 if it brings more than 1,118 home
# at N = 8 with no UAV-UAV collision there and at most 6 at N = 16. Otherwise no test field is
# flown with it.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {clearance: -10.0, separation: -10.0, buffer: 15.0}}
timesteps: 1000000
seed: 0
n_envs: 8
checkpoint_every: 500000
field_stream: 5
learning_rate: 0.0001
learning_rate_schedule: linear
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
course_features: true
course_distance: 20.0
