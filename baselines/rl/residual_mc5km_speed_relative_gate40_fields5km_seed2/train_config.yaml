algo: ppo
scenario: monte_carlo_5km
max_steps: null
scenario_overrides:
  rewards:
    collision: -200.0
    clearance: -1.0
residual: negotiated_apf
alpha: 0.2
residual_channels:
- speed
residual_gate:
- 40.0
- 120.0
residual_speed: relative
residual_charge: 0.0
timesteps: 1000000
seed: 2
n_envs: 32
field_stream: 0
checkpoint_every: 250000
learning_rate: 0.0003
learning_rate_schedule: constant
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
normalize_advantage: true
log_std_init: -1.5
reset_log_std: false
critic_warmup: 0
mask_padding: false
use_sde: false
sde_sample_freq: -1
net_arch:
- 128
- 128
lstm_hidden_size: null
bounds_features: true
surface_features: true
course_features: false
course_distance: null
critic: local
progress_reward: euclidean
geodesic_margin: null
closing_reward: 0.0
closing_horizon: 5.0
closing_distance: null
energy_reward: 0.0
