name: train_fields_2km_clearance
description: >
  train_fields_2km with every step closer than L_safe to an obstacle charged -5 (not -1). At -1 a
  step inside L_safe at full speed straight at the goal nets 0 (progress pays +1 a step), so a
  shallow cut past an obstacle costs nothing against the detour that keeps L_safe; at -5 it costs
  4 a step, more than the few steps of that detour. Training fields for
  configs/ppo_mc5km_rays_geodesic_clearance.yaml. Everything else, the training seed range
  included, is train_fields_2km's; all values are ours.
dt: 0.1
max_steps: 3000
bounds: {min: [0.0, 0.0, 0.0], max: [2000.0, 2000.0, 600.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
generator:
  type: monte_carlo_5km_v2
  n_cylinders_sparse: [5, 10]
  n_cylinders_dense: [15, 25]
  u_width: [400.0, 800.0]
  u_depth: [300.0, 600.0]
  u_region: [600.0, 1400.0]
  start_region: [100.0, 300.0]
  goal_region: [1700.0, 1900.0]
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
rewards: {collision: -200.0, clearance: -5.0}
