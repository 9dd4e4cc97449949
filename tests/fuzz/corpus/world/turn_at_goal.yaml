# A goal with a heading the world checks: the robot must arrive and turn to face +y.
name: turn_at_goal
bounds: {xmin: 0.0, ymin: 0.0, xmax: 6.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 3.5, y: 2.0, yaw: 1.5708, xy_tolerance: 0.25, yaw_tolerance: 0.3}
limits: {time_s: 40}
