# The paper's robot (Nguyen and Vu): two driven wheels and two castors, a body of about
# 0.5 m x 0.4 m, top speed 0.6 m/s reached about 2 s after the start (0.3 m/s^2), and a SICK
# NAV245 laser (360 degrees in 0.25 degree steps, 25 Hz, 0.5 m to 35 m). Braking, reverse
# speed and the turn limits are our assumptions: the paper does not state them.
# Picked by `veer scenario` for worlds with robot.profile: paper (the default).
simulator:
  ros__parameters:
    physics_rate_hz: 100.0
    robot:
      footprint: [0.25, 0.2, -0.25, 0.2, -0.25, -0.2, 0.25, -0.2]
      radius: 0.0
      max_v: 0.6
      min_v: -0.2
      max_w: 1.0
      max_acc_v: 0.3
      max_dec_v: 0.3
      max_acc_w: 1.0
      cmd_timeout_s: 0.5
    laser:
      angle_min: -3.141592653589793
      angle_max: 3.1372293535897931   # -pi + 1439 * 0.25 degrees
      beams: 1440
      range_min: 0.5
      range_max: 35.0
      rate_hz: 25.0
      noise_stddev: 0.012              # the data sheet's statistical error, one sigma
      dropout_probability: 0.0
      x: 0.0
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
    max_v: 0.6
    max_w: 1.0
    corridor_half_width: 0.3
    stop_distance: 1.0

local_costmap:
  ros__parameters:
    rolling_window: true
    global_frame: odom
    robot_base_frame: base_link
    width: 6.0
    height: 6.0
    resolution: 0.05
    footprint: [0.25, 0.2, -0.25, 0.2, -0.25, -0.2, 0.25, -0.2]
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
    controller_frequency: 20.0
    max_v: 0.6
    min_v: 0.0
    max_w: 1.0
    acc_v: 0.3
    dec_v: 0.3
    acc_w: 1.0
    v_samples: 21
    w_samples: 41
    sim_time: 2.0
    sim_dt: 0.05
    dist_cap: 3.0
    # Farther than a rollout at top speed reaches (0.6 m/s x 2 s): at 1.0 m the faster arcs
    # overshoot the look-ahead point, lose heading, and the robot settles at 0.5 m/s.
    lookahead: 1.5
    # Eq. 1 brakes 0.3 s late: one cycle for the command to hold, and margin for the rollout's
    # step and the grid's cell (docs/dwa.md: 0 and 0.1 s let paper case 3 hit the post).
    reaction_time: 0.3
    xy_goal_tolerance: 0.2
    input_timeout_s: 0.5

global_costmap:
  ros__parameters:
    rolling_window: false
    global_frame: map
    robot_base_frame: base_link
    resolution: 0.05
    footprint: [0.25, 0.2, -0.25, 0.2, -0.25, -0.2, 0.25, -0.2]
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
    rotate_speed: 0.5
    back_up_distance: 0.3
    back_up_speed: 0.1

# AMCL on a known map (scenario_amcl.launch.yaml): the product of the beams' likelihoods (the
# flat nav2 sum of p^3 is slow to pull in), a sharp hit model for the NAV245's 12 mm noise on a
# 5 cm map, updates every 10 cm or 0.1 rad, and motion noise for odometry good to a few percent.
amcl:
  ros__parameters:
    laser_model_type: likelihood_field_product
    max_beams: 120
    z_hit: 0.9
    z_rand: 0.1
    sigma_hit: 0.05
    laser_likelihood_max_dist: 1.0
    laser_min_range: 0.5
    laser_max_range: 35.0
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

# Hector-style SLAM (scenario_slam.launch.yaml): the NAV245's ranges; the map is published
# every second so that the global costmap follows it.
slam:
  ros__parameters:
    laser_min_range: 0.5
    laser_max_range: 34.9
    map_size: 60.0
    map_publish_period: 1.0

# The same nodes under Nav2's names (launch-scripts/nav2_compat.launch.yaml).
planner_server: *planner
controller_server: *dwa_controller
bt_navigator: *navigator
