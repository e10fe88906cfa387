# Residual PPO on the negotiated APF for one UAV, correcting its speed only and charged for its
# propulsion energy: declared before training, not a baseline until its rule below is met. Aim:
# the negotiated APF's energy (the `energy` metric: Zeng et al. 2019's rotary-wing power plus
# the kinetic-energy and climb terms). Why speed: that model's power per metre is least at
# 18.29 m/s (8.83 J/m) and the negotiated APF cruises at v_max = 20 m/s (8.91 J/m); its speed
# steps also cost the kinetic-energy term. What the development fields showed (the first 40,
# the negotiated APF alone, once with v_max 18.3 m/s): a scripted speed cap saves 0.92 kJ of
# 58.7 (1.6 %) and costs 27 s of 329. So the residual has something to find, and the cap is the
# comparator it must be set beside (the ablation row below).
# One change against the negotiated APF's own training reward: energy_reward -56.64 per kJ,
# apf_marl.training.energy.range_weight(1.0, 20.0, 0.1): the weight at which a policy that reads
# one step ahead (gamma 0.99 against a 3000-step mission) flies a straight leg at 18.29 m/s, and
# at which a metre flown at that speed pays what it costs (a step's reward stays near zero, so
# ending a mission early never pays). residual_channels [speed]: the turn and climb commands are
# the base's, as they fly (the swarm residuals' obstacle hits came from turn corrections). The
# gate [20, 80] keeps the negotiated APF flying alone near anything it could hit. Exploration
# sigma 0.22 (log std -1.5): the cruise correction the charge asks for is about -0.85 of the
# residual's range, which sigma 0.05 would take most of the budget to reach.
# Ablation rows: the negotiated APF (the base), and the negotiated APF with v_max set to 18.29 m/s
# (`--set 'uav.speed=[0,18.29]'`, the scripted cap), on the same fields.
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
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
