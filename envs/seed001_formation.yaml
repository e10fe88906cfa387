name: seed001_formation
description: >
  Seed 001 §4's formation: the 4 UAVs of seed001_moving_target start close together in the west
  and capture the moving target in formation among 3 cylinders that random-walk at 1 m/s. The
  leader's goal is the target, each follower's the target shifted by its slot of a V that keeps
  pointing east (50 m between slots, half-angle 30 deg; the shape and distances are ours, seed 001
  shows its formation only in figures); a field per reset seed (generator
  seed001_moving_target_v1 with formation_goals).
dt: 0.1
max_steps: 9000
bounds: {min: [0.0, 0.0, 0.0], max: [10000.0, 10000.0, 400.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
formation: {leader: 0, spacing: 50.0, angle_deg: 30.0, tolerance: 10.0, frame: world}
generator: {type: seed001_moving_target_v1, formation_goals: true, start_y: [4700.0, 5300.0],
            min_start_separation: 100.0}
