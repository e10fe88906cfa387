# Controller parameters of seed 000 §3 ("Key parameters are set as follows"), one section per
# controller; `common` applies to all. Values marked "ours" are not given by the seed and are
# this project's choices (docs/controllers/*.md says why).
common:
  k_att: 1.0                 # attractive gain
  k_rep: 40.0                # base repulsive gain
  influence_obstacle: 400.0  # rho0, m
  influence_uav: 400.0       # rho1, m
  safe_distance: 10.0        # L_safe = L_safe^obs, m
  force_saturation: 0.5      # ours: |F| at which the UAV flies at v_max (normalised units)
  length_scale: 100.0        # ours: distances in the force formulas are in units of d1 = 100 m
  heading_time_constant: 5.0 # ours, generic (every controller): omega = heading error / max(this, dt), s (0: dead-beat)
  speed_time_constant: 2.0   # ours, generic (every controller): the speed command approaches v_des with this time constant, s (0: at once)
  turn_memory: 1             # ours, generic (every controller): a turn on the spot keeps its side (0: off)
t_apf: {}
negotiated_apf:
  tau: 20.0                  # look-ahead time, s
  d1_obstacle: 100.0         # d1_obs, m
  d1_uav: 100.0              # d1_uav, m
  goal_exponent: 1.0         # ours: n of rho_g^n (seed: "a positive constant")
  regulating_epsilon: 0.1    # ours: epsilon of pi - theta_F <= epsilon, rad
  regulating_side: 1.0       # ours: +1 turns left of F_rep1, -1 right
  virtual_target_step_deg: 3.0
  high_warning_time: 5.0     # ours: t_c at or below this is a HIGH warning, s
  path_samples: 21           # ours: samples of the predicted path over tau
  criticality_scale: 1000.0  # ours: E_i is sent as tanh(E_i / scale)
  virtual_target_release: 30.0  # ours: a virtual target counts as reached within this, m
  stall_window: 10.0         # ours: a UAV that moved less than stall_distance over this (s) ...
  stall_distance: 10.0       # ours: ... is in a potential well: a new virtual-target scan, m
  prediction_speed: 20.0     # ours: obstacle conflicts are predicted at >= this airspeed along the heading, m/s (0: off)
  safety_margin: 5.0         # ours: conflicts are predicted and virtual targets checked at L_safe + this, m (0: off)
  announce_plans: 1          # seed 000 §2.3.5: the resolving UAV broadcasts its planned heading and speed (0: an ablation, no plans)
  predict_obstacle_motion: 1 # ours (seed 000's future work): obstacle conflicts on the predicted path are found against obstacles moving on at their observed velocity (0: as if they stood still)
  direct_in_uav_conflict: 1  # ours: a UAV with a UAV conflict commands without the heading and speed loops' lag (0: off)
  scan_retries: 1            # ours: a sector scan with every candidate blocked is repeated at 1/2, 1/4, 1/8 radius (0: off)
a_apf: &escape                # our re-implementation (docs/controllers/escape_apf.md); no readable original
  stall_force: 0.02          # ours: |F_total| below this is a local minimum (normalised units)
  stall_window: 10.0         # ours: N steps of the motion test, as seconds
  stall_distance: 10.0       # ours: delta, m moved over the window
  escape_distance: 300.0     # ours: d of V = p +- d n (A-APF) / hexagon radius R (B-APF), m
  waypoint_reach: 30.0       # ours: a virtual target or vertex counts as reached within this, m
  release_clearance: 50.0    # ours: leave the escape when the segment to the goal keeps this clearance, m
  goal_exponent: 1.0         # B-APF's n of rho_g^n (ours, n >= 1)
  waypoint_bounds_check: 1   # ours, generic (every escape waypoint; the negotiated APF's scan has it): keep waypoints L_safe inside the field (0: off)
b_apf: *escape
im_apf:                      # seed 003 (docs/controllers/im_apf.md); its Table 2 kept only k_att = 30
  k_att: 30.0                # seed 003 Table 2 (it scales both attractions alike: the direction does not depend on it)
  detection_distance: 300.0  # ours: d_pre, m (within the 400 m sensing range)
  detection_angle_deg: 120.0 # ours: beta, the detection sector ahead, deg
  sub_target_gain: 6.0       # ours: gamma of eq. 15 in units of the avoided obstacle's d_safe, at least 2 d_pre (obstacles here range from 20 m to 700 m)
  sub_target_exponent: 2.0   # ours: n of eq. 15
  goal_exponent: 1.0         # ours: n of eq. 14 (1: lambda is the dimensionless ratio of distances)
  evaluation_constant: 0.0   # ours: alpha of eq. 11 (it cancels between the two candidates)
  step_min: 0.8              # seed 003 eq. 18: l_min = 0.8 S_t
  step_max: 1.8              # seed 003 eq. 18: l_max = 1.8 S_t (flown at v_max)
  sub_target_reach: 30.0     # ours: a sub-target counts as reached within this, m
  stall_window: 10.0         # ours: Situation 2 (a local minimum) is moving less than stall_distance over this, s ...
  stall_distance: 10.0       # ours: ... m
  prediction_horizon: 20.0   # ours: a neighbor is avoided where it will be at closest approach, at most this far ahead, s (tau of seed 000)
  tangent_sub_target: 1      # ours: sub-targets moved out along L2 until the way to them touches the safety circle (0: at d_safe, eqs 9-10)
  clear_way_check: 1         # ours: of the two sub-targets, one whose way crosses another safety circle loses (seed 003 §3.4 assumes the way is clear; 0: off)
  waypoint_bounds_check: 1   # ours, generic (every escape waypoint): sub-targets L_safe inside the field (0: off)
  first_on_the_way: 1        # ours: the obstacle avoided is the one whose safety circle the way enters first (0: the nearest at risk)
  goal_circle_shrink: 1      # ours: a safety circle that holds the goal shrinks to pass through it (0: off; added after seed003_unreachable_2)
  sub_target_gain_scaled: 1  # ours: gamma of eq. 15 = sub_target_gain * d_safe, at least 2 d_pre (0: always 2 d_pre)
dynamic_apf:                 # seed 001 (docs/controllers/dynamic_apf.md); its text gives no parameter values: all ours
  velocity_gain: 1.0         # ours: k_vel of the target-velocity term (v_g - v), per length_scale
  attraction_range: 1000.0   # ours: the position attraction is capped at this distance, m (seed 001: "a maximum gravitational distance")
  goal_exponent: 2.0         # ours: n of the goal-vanishing repulsion (Ge & Cui 2000, weight (rho_g/rho0)^n capped at 1: both parts vanish at the goal for n > 1)
  relative_velocity_gain: 2.0  # ours: k_rv of the relative-velocity repulsion (eq. 7)
  rotation_gain: 2.0        # ours: k_rot of the rotating vector field (eqs 16-17)
  regulating_epsilon: 0.1    # ours: the direction-coordination force acts when repulsion and attraction are within this of opposite, rad
  ellipsoid: 1               # seed 001 eq. 14: cylinders repel from their enclosing ellipsoid (0: from the cylinder itself)
  floor_never_pushes_down: 1 # ours: a cylinder standing on the floor never pushes the UAV down (0: off)
  consensus_formation: 1     # seed 001 eqs 8-13: followers keep the scenario's formation by consensus (acts only when it has one; 0: off)
  formation_gain: 1.0        # ours: epsilon of eq. 13, per length_scale (as k_att)
  formation_min_distance: 45.0  # ours: in formation the UAVs repel only within this, m (seed 001 step 5's d_min; 30 m let two cross at 5.8 m while forming, development field 0)
  leader_formation_gain: 0.0  # ours: alpha of eq. 12, the leader's pull toward lagging followers (0: off; 0.3 changed nothing on the development fields)
  formation_leader_speed: 0.8  # ours: in formation the leader flies at most this fraction of v_max, so followers can catch up (1: off)
v_formation:                 # seed 004 (docs/controllers/v_formation.md); its tables are images: all values ours
  slot_gain: 0.1             # ours: k_slot, 1/s: the follower's velocity correction toward its slot
  slot_speed: 8.0            # ours: that correction is capped at this, m/s
  agent_repulsion: 15.0      # ours: k of the csch(sigma-norm) push between UAVs closer than the formation spacing, m/s
  sigma_epsilon: 0.1         # Olfati-Saber 2006's epsilon of the sigma-norm
  look_ahead: 8.0            # ours: an obstacle whose safety circle the relative path enters within this is avoided, s
  avoidance_margin: 20.0     # ours: the safety circle is the obstacle's radius + L_safe + this, m (10 m let a crossing obstacle through on a development field)
  cruise_speed: 25.0         # ours: the leader flies at this, below v_max, so that followers can close up, m/s
  repulsion_reach: 3.0       # ours: the csch push acts within this many critical distances (L_safe); V slots are >= the spacing apart
  orbit_rule: 1              # ours: a goal inside a minimum-turn-radius circle is flown straight past until it is outside both (Dubins; 0: off)
  pass_behind: 1             # ours: a moving obstacle is avoided by turning the relative velocity behind it (0: the static turning-circle rule)
  slow_final_approach: 1     # ours: a follower without the leader flies its last approach at v_min, the tightest turn (0: at cruise)
