algo: ppo
scenario: train_fields_2km
max_steps: null
scenario_overrides:
  rewards:
    heading: -20.0
residual: negotiated_apf
alpha: 0.2
residual_channels: null
residual_gate:
- 20.0
- 80.0
residual_charge: 0.0
timesteps: 1000000
seed: 0
n_envs: 32
field_stream: 1
checkpoint_every: 100000
learning_rate: 0.0003
learning_rate_schedule: constant
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
normalize_advantage: false
log_std_init: -3.0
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
