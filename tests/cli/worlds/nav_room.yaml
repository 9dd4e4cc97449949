# A room for driving the navigator by hand (`veer nav goto`): the world's own goal is far in a
# corner, so the run goes on while goals elsewhere come and go.
name: nav_room
bounds: {xmin: 0.0, ymin: 0.0, xmax: 6.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 5.5, y: 0.5, xy_tolerance: 0.1}
limits: {time_s: 3600}
obstacles:
  - {type: rectangle, x: 4.5, y: 3.0, width: 1.0, height: 1.0}
