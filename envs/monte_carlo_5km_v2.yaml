name: monte_carlo_5km_v2
description: >
  Seed 000 §3.5's random 5000 m x 5000 m field with three category axes drawn per field: the goal
  near an obstacle or far from every one, the U-shape absent, placed at random or facing the start
  on the start-goal line, and sparse (10-20) or dense (40-60) cylinders. One UAV corner to corner.
  Frozen generator monte_carlo_5km_v2; each field's category is in episodes.csv (docs/scenarios.md).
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
  type: monte_carlo_5km_v2
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
