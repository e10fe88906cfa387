name: train_swarm_2km
description: >
  Training fields for learned swarm policies (not a benchmark): monte_carlo_5km_swarm's crossing
  missions shrunk to a 2000 m x 2000 m field. generator.n_uavs UAVs (default 8) whose straight
  paths cross near one point, legs of 600-800 m (~1.4 km a mission, a third of a test mission),
  10-20 cylinders of the test fields' sizes (about three times their density) and one U-shape of
  400-800 m, 100 ms link latency as on the test fields. Rewards charge a collision (an obstacle,
  another UAV or the bounds) -200, and every step closer than L_safe to an obstacle or to another
  UAV -1 (what safe success forbids). Trained on with reset seeds of the training range only
  (docs/training.md); all values are ours.
dt: 0.1
max_steps: 2000
bounds: {min: [0.0, 0.0, 0.0], max: [2000.0, 2000.0, 600.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
observation: {neighbors: 6}
generator:
  type: monte_carlo_5km_swarm_v1
  n_uavs: 8
  n_cylinders: [10, 20]
  u_width: [400.0, 800.0]
  u_depth: [300.0, 600.0]
  u_region: [600.0, 1400.0]
  crossing_region: [850.0, 1150.0]
  crossing_spread: 100.0
  leg_length: [600.0, 800.0]
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
rewards: {collision: -200.0, clearance: -1.0, separation: -1.0}
