# A box drives at the robot faster than it can get out of the way.
name: head_on
bounds: {xmin: 0.0, ymin: 0.0, xmax: 8.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 7.0, y: 2.0, xy_tolerance: 0.25}
limits: {time_s: 30}
dynamic_obstacles:
  - {type: rectangle, width: 0.5, height: 0.5, speed: 1.0, waypoints: [[6.5, 2.0], [0.5, 2.0]],
     mode: once, start_time_s: 1.0}
