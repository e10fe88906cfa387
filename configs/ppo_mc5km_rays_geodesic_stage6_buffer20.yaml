# A sixth stage for the geodesic recipe that widens the buffer again: from each seed's
# ppo_mc5km_rays_geodesic_stage5_buffer15 final weights, 1 M agent-steps more with a step closer
# than 20 m to an obstacle charged -30 (the fifth stage: 15 m), the learning rate falling linearly
# from 5e-5 to 0, on training fields of its own (field_stream 6). The geodesic path keeps its 10 m
# margin; scoring keeps L_safe = 10 m. The fifth stage's final weights (its start) are the
# ablation row; more training at 15 m was not run beside it.
# Why: the fifth stage's test failures are still mostly successes inside L_safe on seeds 0 and 1
# (18 and 27 of 300); its development rows showed the median closest approach rising by about
# 5 m with the buffer.
#
# Declared before it trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage5_buffer15_seedS/model.zip
# Rule, fixed before any field is flown with it: its three final models fly the first 100
# development fields (apf-marl eval --scenario monte_carlo_5km --episodes 100 --split
# development), the fields on which the fifth stage scored 274 safe successes (94, 85, 95). They
# fly the 300 test fields if they total more than 274 there (a bar that favours the fifth stage,
# which was flown because of that count). Otherwise no test field is flown with it.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {uav: {safe_distance: 20.0}, rewards: {clearance: -30.0}}
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 6
checkpoint_every: 500000
learning_rate: 0.00005
learning_rate_schedule: linear
n_steps: 256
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
progress_reward: geodesic
geodesic_margin: 10.0
