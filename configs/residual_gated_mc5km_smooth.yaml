# Residual PPO on the negotiated APF for one UAV with the residual gate, declared before
# training, not a baseline. Aim: the negotiated APF's heading change (6.97 rad a mission on the
# test fields, against IM-APF's 4.18) without losing any of its safe success.
# Two changes from residual_mc5km_rays, whose seeds traded the L_safe margin for progress and
# changed nothing that matters:
# - residual_gate [20, 80]: the correction fades linearly from full authority 80 m from the
#   nearest obstacle surface, wall, floor or ceiling to none at 20 m, where the negotiated APF
#   flies alone (a project addition; docs/training.md);
# - train_fields_2km_smooth: train_fields_2km with turning charged -1.0 (not -0.01) times the
#   mean square of the normalised turn and climb commands, so that smoother flight pays.
# Its ablation, configs/residual_mc5km_smooth.yaml, is this without the gate.
# Rule, fixed before any field is flown with it: fly the three seeds on the 300 test fields only
# if, on the 40 development fields, every seed keeps at least 39 of the negotiated APF's 40 safe
# successes and at least two seeds lower the heading change on the fields both solve with a
# paired 95 % CI below zero.
algo: ppo
scenario: train_fields_2km_smooth
residual: negotiated_apf
alpha: 0.2
residual_gate: [20.0, 80.0]
timesteps: 500000
seed: 0
n_envs: 32
checkpoint_every: 100000
learning_rate: 0.0003
n_steps: 256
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
