name: train_fields_2km
description: >
  Training fields for learned policies (not a benchmark): monte_carlo_5km_v2's random field
  shrunk to 2000 m x 2000 m with about twice its obstacle density (5-10 or 15-25 cylinders of the
  test fields' sizes, one U-shape of 400-800 m, or none, or facing the start; goals near an
  obstacle or clear), one UAV corner to corner (~2.3 km, a third of a test mission). Every
  obstacle a UAV meets on a test field it meets here three times as often. Rewards charge a
  collision -200 and every step closer than L_safe to an obstacle -1 (what safe success forbids).
  Trained on with reset seeds of the training range only (docs/training.md); all values are ours.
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
rewards: {collision: -200.0, clearance: -1.0}
