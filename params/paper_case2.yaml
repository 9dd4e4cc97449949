# Table 1 of the paper, case 2: the weights of the DWA objective (eq. 4).
dwa_controller:
  ros__parameters:
    alpha: 1.0
    beta: 0.1
    gamma: 0.5
