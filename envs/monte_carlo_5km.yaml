name: monte_carlo_5km
description: >
  Seed 000 §3.5: a random 5000 m x 5000 m field per reset seed: 20-40 cylinders and one large
  U-shaped obstacle, one UAV flying corner to corner. Frozen generator monte_carlo_5km_v1
  (docs/scenarios.md gives its parameters and statistics).
dt: 0.1
max_steps: 6000
bounds: {min: [0.0, 0.0, 0.0], max: [5000.0, 5000.0, 600.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
generator:
  type: monte_carlo_5km_v1
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
