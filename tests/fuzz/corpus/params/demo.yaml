# Parameters of the talker/listener demo (ROS 2 parameter file form).
/**:
  ros__parameters:
    use_sim_time: false
talker:
  ros__parameters:
    rate_hz: 2.0
    message: "Hello World"
