name: complex_u_clutter
description: >
  Seed 000 §3.5 complex scene: a large U-shaped obstacle (700 m wide, 500 m deep) opening toward
  the start, with the goal behind its base, among 14 random cylinders (drawn once with seed 7, kept 120 m
  from the U and 400 m from start and goal, and written here, so the scene is fixed).
dt: 0.1
max_steps: 6000
bounds: {min: [-1500.0, -1500.0, 0.0], max: [1500.0, 1500.0, 450.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
agents:
  - {start: [-1000.0, 0.0, 100.0], goal: [900.0, 0.0, 100.0]}
obstacles:
  - {type: u_shape, center: [0.0, 0.0], width: 700.0, depth: 500.0, thickness: 30.0, height: [0.0, 350.0], yaw: 3.141592653589793}
  - {type: cylinder, center: [1032.8, 716.8], radius: 46.9, height: [0.0, 233.8]}
  - {type: cylinder, center: [971.2, -1286.3], radius: 35.5, height: [0.0, 323.2]}
  - {type: cylinder, center: [-142.8, 11.8], radius: 33.9, height: [0.0, 283.0]}
  - {type: cylinder, center: [38.7, -87.9], radius: 26.2, height: [0.0, 337.6]}
  - {type: cylinder, center: [-799.8, 499.3], radius: 25.4, height: [0.0, 230.1]}
  - {type: cylinder, center: [-1290.3, 858.1], radius: 37.9, height: [0.0, 223.2]}
  - {type: cylinder, center: [628.6, -1062.1], radius: 47.4, height: [0.0, 281.2]}
  - {type: cylinder, center: [-313.4, 1244.7], radius: 53.6, height: [0.0, 288.5]}
  - {type: cylinder, center: [421.8, -957.8], radius: 55.6, height: [0.0, 326.8]}
  - {type: cylinder, center: [-677.3, -1201.1], radius: 39.4, height: [0.0, 331.4]}
  - {type: cylinder, center: [-332.3, -1221.1], radius: 25.9, height: [0.0, 218.4]}
  - {type: cylinder, center: [-405.1, 234.8], radius: 55.5, height: [0.0, 302.6]}
  - {type: cylinder, center: [49.7, 689.6], radius: 37.4, height: [0.0, 336.4]}
  - {type: cylinder, center: [334.0, 761.9], radius: 25.5, height: [0.0, 277.0]}
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
