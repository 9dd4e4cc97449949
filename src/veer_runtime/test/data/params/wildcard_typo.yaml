/**:
  ros__parameters:
    use_sim_time: true
    use_sim_tim: true
