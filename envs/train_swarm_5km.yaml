name: train_swarm_5km
description: >
  Training fields for learned swarm policies (not a benchmark): monte_carlo_5km_swarm's own
  generator (generator.n_uavs UAVs, default 8, whose straight paths cross near one point of a
  5000 m x 5000 m field of 20-40 cylinders and one U-shape, 100 ms latency), drawn only from
  training reset seeds, so never a field it is scored on. Six neighbor slots at every N (a policy
  trained here flies N = 4 to 16). Rewards charge a collision (an obstacle, another UAV or the
  bounds) -200, and every step closer than L_safe to an obstacle or to another UAV -1 (what safe
  success forbids). docs/training.md; the reward values are ours.
dt: 0.1
max_steps: 6000
bounds: {min: [0.0, 0.0, 0.0], max: [5000.0, 5000.0, 600.0]}
uav:
  speed: [0.0, 20.0]
  turn_rate: [-0.5, 0.5]
  climb_rate: [-0.5, 0.5]
  radius: 1.0
  safe_distance: 10.0
  goal_radius: 10.0
  sensing_range: 400.0
observation: {neighbors: 6}
generator:
  type: monte_carlo_5km_swarm_v1
  n_uavs: 8
link: {delay: 0.1, drop: 0.0, range: null, message_size: 4}
rewards: {collision: -200.0, clearance: -1.0, separation: -1.0}
