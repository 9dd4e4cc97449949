# A long empty hall for the sensor-fault runs (tests/faults/test_sensor_faults.py): a straight
# drive of 12 m, long enough for several faults in one run, each one starting
# while the robot drives at 0.6 m/s and leaving it room to stop and speed up again.
name: long_hall
bounds: {xmin: 0.0, ymin: 0.0, xmax: 14.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 13.0, y: 2.0, xy_tolerance: 0.3}
limits: {time_s: 90}
