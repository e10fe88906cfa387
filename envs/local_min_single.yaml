name: local_min_single
description: >
  Seed 000 §3.3a: one obstacle between start and goal, just off the straight line and close to
  the goal: plain APF gets around it but is held in a local minimum short of the goal.
dt: 0.1
max_steps: 6000
bounds: {min: [-1000.0, -1000.0, 0.0], max: [1000.0, 1000.0, 400.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
agents:
  - {start: [-700.0, 0.0, 100.0], goal: [250.0, 0.0, 100.0]}
obstacles:
  - {type: cylinder, center: [120.0, 15.0], radius: 60.0, height: [0.0, 300.0]}
