name: u_trap
description: >
  Seed 000 §3.4: one UAV whose straight path to the goal enters the mouth of a U-shaped
  obstacle that opens toward it; the goal lies behind the U's base.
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
agents:
  - {start: [-600.0, 0.0, 100.0], goal: [600.0, 0.0, 100.0]}
obstacles:
  - {type: u_shape, center: [0.0, 0.0], width: 400.0, depth: 300.0, thickness: 20.0,
     height: [0.0, 300.0], yaw: 3.141592653589793}
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
