name: target_near_obstacle
description: >
  Seed 000 §3.2a (goal non-reachable with obstacle nearby): the goal lies 30 m in front of a
  cylinder, on the far side as seen from the start, well inside the obstacle's 400 m influence
  range, so plain APF's repulsion outweighs the vanishing attraction near the goal.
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
  - {start: [-700.0, 0.0, 100.0], goal: [0.0, 0.0, 100.0]}
obstacles:
  - {type: cylinder, center: [80.0, 0.0], radius: 50.0, height: [0.0, 300.0]}
