name: crossing_3uav
description: >
  Seed 000 §3.1: three UAVs whose straight paths cross near the origin at the same time
  (eastbound, northbound and north-eastbound), 100 ms link latency, no obstacles.
dt: 0.1
max_steps: 6000
bounds: {min: [-1000.0, -1000.0, 0.0], max: [1000.0, 1000.0, 300.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
agents:
  - {start: [-800.0, 0.0, 100.0], goal: [800.0, 0.0, 100.0]}
  - {start: [0.0, -800.0, 100.0], goal: [0.0, 800.0, 100.0]}
  - {start: [-560.0, -560.0, 100.0], goal: [560.0, 560.0, 100.0]}
obstacles: []
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
wind: {velocity: [0.0, 0.0, 0.0]}
