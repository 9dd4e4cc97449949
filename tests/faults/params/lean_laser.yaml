# The fault runs' laser: the paper robot's NAV245 with 1 degree steps in place of 0.25 degree
# (360 beams, not 1440), so the lockstep runs of tests/faults cost a quarter of the laser work;
# the faults do not care how dense the scan is.
simulator:
  ros__parameters:
    laser:
      beams: 360
      angle_max: 3.12413936106985   # -pi + 359 degrees
