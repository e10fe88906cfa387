name: local_min_multi
description: >
  Seed 000 §3.3b: two cylinders placed symmetrically about the straight path leave a 60 m gap;
  their balanced repulsion stops plain APF in front of the gap.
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
  - {start: [-700.0, 0.0, 100.0], goal: [700.0, 0.0, 100.0]}
obstacles:
  - {type: cylinder, center: [0.0, 80.0], radius: 50.0, height: [0.0, 300.0]}
  - {type: cylinder, center: [0.0, -80.0], radius: 50.0, height: [0.0, 300.0]}
