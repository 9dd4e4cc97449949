# Parameters of the talker/listener demo, in ROS 2 form.
/**:
  ros__parameters:
    use_sim_time: false
    qos_depth: 10
talker:
  ros__parameters:
    rate_hz: 2.5
    topic: chatter
    greeting: "5"
    limits:
      max: 3
      min: -1
    weights: [1, 2.5]
/ns/*:
  ros__parameters:
    qos_depth: 20
/**/listener:
  ros__parameters:
    topics: [a, b]
    flags: [true, false, yes]
