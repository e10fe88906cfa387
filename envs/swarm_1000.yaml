name: swarm_1000
description: >
  A large swarm: 1,000 UAVs with random missions (at least 2 km long) across a 10 km x 10 km
  field of 300 obstacles (cylinders, boxes and U-shapes in turn, a third of them moving at up to
  3 m/s), 100 ms link latency; a new field per reset seed (generator swarm_field_v1). All values
  are ours (no seed paper flies a swarm this large); `--set generator.n_uavs=N` scales it.
dt: 0.1
max_steps: 6000
bounds: {min: [0.0, 0.0, 0.0], max: [10000.0, 10000.0, 500.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
generator: {type: swarm_field_v1}
