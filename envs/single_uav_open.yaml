name: single_uav_open
description: >
  A learning sanity check, not from the seeds: one UAV in open air, its goal 400 m away at 90
  degrees to its left, so flying straight (or at random) misses; no obstacles, no neighbors;
  a 30 m goal radius.
dt: 0.1
max_steps: 600
bounds: {min: [-1000.0, -1000.0, 0.0], max: [1000.0, 1000.0, 300.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 30.0
  sensing_range: 400.0
agents:
  - {start: [0.0, 0.0, 100.0], goal: [0.0, 400.0, 100.0], heading: 0.0}
obstacles: []
observation: {obstacles: 0}
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
