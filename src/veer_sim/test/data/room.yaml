# A 10 m x 6 m room for the component tests: one post, one box moving across.
name: test_room
frame: map
bounds: {xmin: 0.0, ymin: 0.0, xmax: 10.0, ymax: 6.0}
walls: true
robot:
  start: {x: 1.0, y: 3.0, yaw: 0.0}
goal: {x: 8.0, y: 3.0, xy_tolerance: 0.25}
limits: {time_s: 30}
obstacles:
  - {type: circle, x: 5.0, y: 5.0, radius: 0.3}
dynamic_obstacles:
  - {type: rectangle, width: 0.4, height: 0.4, speed: 0.5, waypoints: [[6.0, 1.0], [6.0, 5.0]],
     mode: pingpong}
