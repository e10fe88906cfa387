algo: ppo
scenario: train_swarm_5km
max_steps: null
scenario_overrides:
  uav:
    safe_distance: 15.0
  rewards:
    clearance: -3.0
    separation: -10.0
residual: null
alpha: 0.5
residual_gate: null
timesteps: 1000000
seed: 2
n_envs: 8
field_stream: 4
checkpoint_every: 500000
learning_rate: 0.0001
learning_rate_schedule: linear
n_steps: 128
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
course_features: true
course_distance: 20.0
critic: local
progress_reward: euclidean
geodesic_margin: null
closing_reward: 0.0
closing_horizon: 5.0
closing_distance: null
