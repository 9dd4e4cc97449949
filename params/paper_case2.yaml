# Table 1 of the paper, case 2: the weights of the DWA objective (eq. 4).
dwa_controller:
  ros__parameters:
    alpha: 1.0
    beta: 0.1
    gamma: 0.5
    # The moving box: our DWA's prediction (docs/dwa.md), which the paper's DWA does not have;
    # without it the box hits the robot in case 2 (docs/results.md).
    predict_moving_obstacles: true
