# A goal 8 m away with 3 s to get there.
name: far_goal
bounds: {xmin: 0.0, ymin: 0.0, xmax: 10.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 9.0, y: 2.0, xy_tolerance: 0.25}
limits: {time_s: 3}
