# PPO from scratch with the bound loss from its first update: ppo_mc5km_rays_geodesic's recipe
# (same training fields, inputs, network, PPO settings, 2 M agent-steps) with one change,
# bound_loss: 1.0 (docs/training.md "Bound loss"): a charge of 1.0 * sum over the three channels
# of max(0, |mean| - 1.1)^2 on the policy's mean action. ppo_mc5km_rays_geodesic, the same
# training seeds, is its ablation row.
# Why: every seed of the curriculum ends with its speed channel's mean near +2, flying v_max in
# 96-99.8 % of its steps, corners included, where the negotiated APF slows; the same charge
# added as a tenth stage (ppo_mc5km_rays_geodesic_stage10_bound) pulled every mean inside the
# bound in its first update and lost on development fields 1160-1319, slowing where slowing does
# not help. From scratch the speed channel never saturates, so the policy can learn where to slow
# while it learns to fly.
#
# Declared before it trained, for training seeds 0-5 (3-5 under baselines/rl/replication/). Each S:
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
# Rule, fixed before any field is flown with it: its six final models and ppo_mc5km_rays_geodesic's
# six (seeds 0-2 and the replication's 3-5) fly development fields 1320-1399 (apf-marl eval
# --scenario monte_carlo_5km --split development --first-episode 1320 --episodes 80), which
# nothing has flown. It flies the 300 test fields, beside the ablation's seeds there, if its six
# seeds have more safe successes on those fields than the ablation's six. Otherwise no test
# field is flown with it.
algo: ppo
scenario: train_fields_2km
timesteps: 2000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0003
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
bound_loss: 1.0
