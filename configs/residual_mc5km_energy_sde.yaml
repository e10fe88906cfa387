# residual_mc5km_energy with state-dependent exploration (use_sde: true, log std -3.2: the same
# action noise at the start, 0.22, as -1.5 without gSDE for this network and these inputs,
# docs/training.md "State-dependent exploration"). One change; residual_mc5km_energy is its
# ablation row. Declared after the 160 development fields of residual_mc5km_energy and
# residual_mc5km_energy_quiet, before any field was flown with it. What those showed: with fresh
# noise of sigma 0.22 every step, the seeds flew slower than the range speed (15.1-16.1 m/s for
# two seeds), spent more energy and stalled; with sigma 0.05 they kept their base's safe
# successes (158, 159, 159 of 159) but hardly changed speed (time to goal +4, +2, -1 s) or energy
# (+0.35, -0.09, +0.10 kJ; one interval above zero). Our reading: fresh noise is billed through
# the kinetic-energy term at every step. A jump of sigma_v = 0.1 m/s at 20 m/s costs
# m v sigma_v = 4 J, about 0.23 of reward, where the cruise speed it explores changes a step's
# reward by about 0.001; at sigma 0.22 the billed noise grows with v and pushes the best speed
# down to about 13.6 m/s. gSDE draws the noise as a function of the state, fixed for a rollout,
# so along a leg the speed it explores is held, not jittered, and the kinetic term bills the
# exploration only when the state changes.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with it (the first 160 development fields of
# monte_carlo_5km, apf-marl eval ... --episodes 160 --split development): fly the three seeds on
# the 300 test fields only if every seed keeps at least the negotiated APF's safe successes less
# one and at least two seeds lower the energy on the fields both solve with a paired 95 % CI
# below zero. On the test fields the target is met for a seed whose energy falls with a paired
# 95 % CI below zero and whose safe successes are not significantly fewer (McNemar, 5 %).
algo: ppo
scenario: train_fields_2km
residual: negotiated_apf
alpha: 0.2
residual_channels: [speed]
residual_gate: [20.0, 80.0]
energy_reward: -56.64
timesteps: 1000000
seed: 0
n_envs: 32
checkpoint_every: 250000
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
