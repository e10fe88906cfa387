name: ring_swap_6uav
description: >
  Six UAVs evenly spaced on a 250 m-radius circle, each flying to the antipodal point: every
  straight path crosses the centre at the same time (a standard multi-agent stress case).
dt: 0.1
max_steps: 3000
bounds: {min: [-600.0, -600.0, 0.0], max: [600.0, 600.0, 300.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
agents:
  - {start: [250.000, 0.000, 100.0], goal: [-250.000, -0.000, 100.0]}
  - {start: [125.000, 216.506, 100.0], goal: [-125.000, -216.506, 100.0]}
  - {start: [-125.000, 216.506, 100.0], goal: [125.000, -216.506, 100.0]}
  - {start: [-250.000, 0.000, 100.0], goal: [250.000, -0.000, 100.0]}
  - {start: [-125.000, -216.506, 100.0], goal: [125.000, 216.506, 100.0]}
  - {start: [125.000, -216.506, 100.0], goal: [-125.000, 216.506, 100.0]}
obstacles: []
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
