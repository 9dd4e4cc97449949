# Table 1 of the paper, case 1: the weights of the DWA objective (eq. 4).
dwa_controller:
  ros__parameters:
    alpha: 0.85
    beta: 0.15
    gamma: 0.1
