# A wall across the whole room between the robot and the goal.
name: unreachable
bounds: {xmin: 0.0, ymin: 0.0, xmax: 6.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 5.0, y: 2.0, xy_tolerance: 0.25}
limits: {time_s: 30}
obstacles:
  - {type: segment, from: [3.0, 0.0], to: [3.0, 4.0], thickness: 0.2}
