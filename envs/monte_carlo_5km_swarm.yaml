name: monte_carlo_5km_swarm
description: >
  A swarm Monte Carlo in seed 000 §3.5's kind of field: generator.n_uavs UAVs (default 8) whose
  straight paths cross near one point of a 5000 m x 5000 m field of 20-40 cylinders and one
  U-shape, 100 ms link latency. Frozen generator monte_carlo_5km_swarm_v1 (docs/scenarios.md).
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
  type: monte_carlo_5km_swarm_v1
  n_uavs: 8
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
