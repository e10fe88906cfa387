# A sixth stage for the geodesic recipe with two tiers of clearance charge: from each seed's
# ppo_mc5km_rays_geodesic_stage5_buffer15 final weights, 1 M agent-steps more with a step closer
# than 15 m to an obstacle charged -30 (rewards.buffer, the fifth stage's zone) and a step closer
# than L_safe = 10 m charged a further -30 (rewards.intrusion), the learning rate falling linearly
# from 5e-5 to 0, on the training fields of the 20 m sixth stage (field_stream 6). The UAV's L_safe
# stays 10 m, so the geodesic path keeps its 10 m margin and scoring L_safe = 10 m.
#   Its twin, ppo_mc5km_rays_geodesic_stage6_buffer15_more (the same without the inner tier), is
# its ablation row, and was declared with it under the same rule.
# Why: the fifth stage charges a step at 14 m as much as one at 6 m, so a policy already inside
# the buffer has no reason to keep out of L_safe; on the first 100 development fields its
# remaining failures are mostly short dips inside L_safe on missions it completes (seed 1: 10 of
# its 15 failures, closest approach 5.1-9.7 m, 0.2-1.1 s inside).
#
# Declared before it trained. Each seed S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS \
#       --init-from baselines/rl/ppo_mc5km_rays_geodesic_stage5_buffer15_seedS/model.zip
# Rule, fixed before any field is flown with either: both stages' three final models fly the
# first 100 development fields (apf-marl eval --scenario monte_carlo_5km --episodes 100 --split
# development), the fields on which the fifth stage scored 274 safe successes (94, 85, 95). The
# stage with more safe successes there flies the 300 test fields if it also totals more than 274
# (a bar that favours the fifth stage, which was flown because of that count); a tie between the
# two flies neither. Otherwise no test field is flown with them.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {clearance: -30.0, buffer: 15.0, intrusion: -30.0}}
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
