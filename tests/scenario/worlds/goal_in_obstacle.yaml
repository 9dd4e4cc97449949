# The goal lies inside a box: the navigator must refuse it and say why.
name: goal_in_obstacle
bounds: {xmin: 0.0, ymin: 0.0, xmax: 6.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 4.5, y: 2.0, xy_tolerance: 0.25}
limits: {time_s: 30}
obstacles:
  - {type: rectangle, x: 4.5, y: 2.0, width: 1.0, height: 1.0}
