# residual_mc5km_heading with state-dependent exploration (use_sde: true, log σ -3.2): the same
# action noise at the start (0.22, measured on the first training observations; docs/training.md),
# but a function of the state, redrawn once per rollout, instead of fresh noise at every step.
# Declared after the development rows of residual_mc5km_heading and _heading_quiet, before any
# field was flown with it. What those rows showed: with fresh noise of σ 0.22 the heading change
# rose (+0.62, +1.10, +1.30 rad); with σ 0.05 it did not move (-0.02, -0.18, -0.03). Our reading:
# per-step noise turns the UAV every step and the charge bills that, drowning the signal of the
# base's weave; with little noise there is nothing to learn from.
# What the weave is (development mission 11, steps 1610-1710, 200-245 m from the nearest
# obstacle): the predicted path over τ = 20 s grazes an obstacle's L_safe zone for one step, the
# conflict coefficient jumps from 0 to cos(π/2 · 13/20) ≈ 0.5, the UAV is kicked 0.05 rad away,
# and the attraction turns it back 0.004 rad a step until the path grazes again 12-15 steps later.
# A correction that holds the heading through such a stretch (ω +0.08 against the pull, within
# α = 0.2) removes both turns; a state-dependent noise explores exactly such held corrections.
# One change; residual_mc5km_heading is its ablation row.
#
# Rule, fixed before any field is flown with it (the 40 development fields of monte_carlo_5km,
# apf-marl eval ... --split development): fly the three seeds on the 300 test fields only if
# every seed keeps at least 39 of the negotiated APF's 40 safe successes and at least two seeds
# lower the heading change on the fields both solve with a paired 95 % CI below zero.
algo: ppo
scenario: train_fields_2km
scenario_overrides: {rewards: {heading: -20.0}}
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
log_std_init: -3.2
use_sde: true
net_arch: [128, 128]
bounds_features: true
surface_features: true
