# The BARN benchmark's robot (a Clearpath Jackal): a 0.508 m x 0.430 m differential-drive base,
# top speed 2.0 m/s, with a 270-degree, 720-beam laser (0.1 m to 30 m). The acceleration and
# turn limits are our own picks; BARN does not fix them.
# Picked by `veer scenario` for worlds with robot.profile: barn.
simulator:
  ros__parameters:
    physics_rate_hz: 100.0
    robot:
      footprint: [0.254, 0.215, -0.254, 0.215, -0.254, -0.215, 0.254, -0.215]
      radius: 0.0
      max_v: 2.0
      min_v: -0.5
      max_w: 2.0
      max_acc_v: 2.0
      max_dec_v: 3.0
      max_acc_w: 3.0
      cmd_timeout_s: 0.5
    laser:
      angle_min: -2.356194490192345
      angle_max: 2.356194490192345
      beams: 720
      range_min: 0.1
      range_max: 30.0
      rate_hz: 10.0
      noise_stddev: 0.01
      dropout_probability: 0.0
      x: 0.12
      y: 0.0
      z: 0.3
      yaw: 0.0
    odometry:
      rate_hz: 50.0
      v_noise: 0.01
      w_noise: 0.02
      slip: 0.0

go_to_goal:
  ros__parameters:
    max_v: 1.0
    max_w: 2.0
    corridor_half_width: 0.3
    stop_distance: 0.6

local_costmap:
  ros__parameters:
    rolling_window: true
    global_frame: odom
    robot_base_frame: base_link
    width: 6.0
    height: 6.0
    resolution: 0.05
    footprint: [0.254, 0.215, -0.254, 0.215, -0.254, -0.215, 0.254, -0.215]
    footprint_padding: 0.01
    update_on_scan: true
    update_frequency: 5.0
    publish_frequency: 2.0
    obstacle_layer:
      obstacle_max_range: 2.9
      raytrace_max_range: 3.5
    inflation_layer:
      inflation_radius: 0.55
      cost_scaling_factor: 10.0
    static_layer:
      enabled: false

dwa_controller: &dwa_controller
  ros__parameters:
    # Not the robot's but the algorithm's, and out of place in a robot's file: on BARN's
    # clutter the space-time planner (the default) stops in front of gaps that the paper's
    # DWA passes (16 of 20 soak goals on barn_000 against 20 of 20; 47 of 50 BARN worlds on
    # seed 0), so this robot still runs the DWA without prediction (docs/results.md).
    planner: dwa
    predict_moving_obstacles: false
    controller_frequency: 20.0
    max_v: 2.0
    min_v: 0.0
    max_w: 2.0
    acc_v: 2.0
    dec_v: 3.0
    acc_w: 3.0
    v_samples: 21
    w_samples: 41
    # A look-ahead point close to the robot: the heading term then follows the plan (which
    # keeps to the middle of the gaps) instead of cutting towards a point past the next post.
    # The heading is judged where an arc is after sim_time, so an arc that runs past the
    # point loses it: sim_time 1.0 s lets the robot reach 0.5 m/s, 1.5 s only 0.33 m/s.
    # BARN's 50 worlds (docs/results.md): 82 % success at 1.5 s / 1.0 m, 96-98 % at
    # 1.5 s / 0.5 m (mean time 30 s), 96-98 % at 1.0 s / 0.5 m (20 s), four noise seeds each.
    sim_time: 1.0
    sim_dt: 0.05
    dist_cap: 3.0
    lookahead: 0.5
    xy_goal_tolerance: 0.2
    input_timeout_s: 0.5

global_costmap:
  ros__parameters:
    rolling_window: false
    global_frame: map
    robot_base_frame: base_link
    resolution: 0.05
    footprint: [0.254, 0.215, -0.254, 0.215, -0.254, -0.215, 0.254, -0.215]
    footprint_padding: 0.01
    update_on_scan: false
    update_frequency: 2.0
    publish_frequency: 1.0
    obstacle_layer:
      obstacle_max_range: 2.9
      raytrace_max_range: 3.5
    inflation_layer:
      inflation_radius: 0.55
      cost_scaling_factor: 10.0
    static_layer:
      enabled: true
      track_unknown_space: false

planner: &planner
  ros__parameters:
    planner: hybrid
    time_budget_s: 2.0
    cost_weight: 2.0
    allow_unknown: true
    allow_goal_tolerance: true
    goal_tolerance: 0.5
    # The DWA's disc cover is up to 2 cm wider than the footprint: plans leave it room.
    footprint_padding: 0.03
    replan_frequency: 1.0
    replan_lookahead: 3.0

navigator: &navigator
  ros__parameters:
    global_frame: map
    robot_base_frame: base_link
    xy_goal_tolerance: 0.25
    yaw_goal_tolerance: 0.25
    progress_radius: 0.5
    progress_time: 10.0
    controller_patience: 3.0
    input_fault_timeout: 30.0
    recoveries: [clear_local_costmap, rotate, back_up, replan]
    rotate_angle: 1.57
    rotate_speed: 1.0
    back_up_distance: 0.3
    back_up_speed: 0.2

# AMCL on a known map (scenario_amcl.launch.yaml): as the paper robot's (robot_paper.yaml), with
# the Jackal's laser ranges.
amcl:
  ros__parameters:
    laser_model_type: likelihood_field_product
    max_beams: 120
    z_hit: 0.9
    z_rand: 0.1
    sigma_hit: 0.05
    laser_likelihood_max_dist: 1.0
    laser_min_range: 0.1
    laser_max_range: 30.0
    update_min_d: 0.1
    update_min_a: 0.1
    alpha1: 0.05
    alpha2: 0.05
    alpha3: 0.05
    alpha4: 0.05
    min_particles: 500
    max_particles: 2000
    transform_tolerance: 0.1
    # Augmented MCL: a fast average that drops within a few updates of a kidnapping.
    recovery_alpha_slow: 0.001
    recovery_alpha_fast: 0.5
    recovery_reset_averages: false

# Hector-style SLAM (scenario_slam.launch.yaml): the Jackal's laser ranges.
slam:
  ros__parameters:
    laser_min_range: 0.1
    laser_max_range: 29.9
    map_size: 60.0
    map_publish_period: 1.0
    # Wide enough that the goal, 10 m ahead past what the 270-degree laser sees, is on the map.
    map_publish_margin: 12.0

# The same nodes under Nav2's names (launch-scripts/nav2_compat.launch.yaml).
planner_server: *planner
controller_server: *dwa_controller
bt_navigator: *navigator
