algo: ppo
scenario: train_fields_2km
max_steps: null
scenario_overrides:
  uav:
    safe_distance: 20.0
  rewards:
    clearance: -30.0
residual: null
alpha: 0.5
residual_gate: null
timesteps: 1000000
seed: 1
n_envs: 32
field_stream: 6
checkpoint_every: 500000
learning_rate: 5.0e-05
learning_rate_schedule: linear
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -0.5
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
progress_reward: geodesic
geodesic_margin: 10.0
closing_reward: 0.0
closing_horizon: 5.0
closing_distance: null
