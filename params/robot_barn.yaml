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
