# Noise, a turn and two moving obstacles: the world of the determinism test.
name: busy_room
bounds: {xmin: 0.0, ymin: 0.0, xmax: 10.0, ymax: 8.0}
walls: true
robot:
  start: {x: 1.0, y: 1.0, yaw: 0.0}
goal: {x: 8.5, y: 6.5, xy_tolerance: 0.25}
limits: {time_s: 60}
obstacles:
  - {type: circle, x: 3.0, y: 5.0, radius: 0.4}
  - {type: rectangle, x: 6.0, y: 2.0, width: 0.8, height: 0.5, yaw: 0.4}
dynamic_obstacles:
  - {type: circle, radius: 0.25, speed: 0.4, waypoints: [[2.0, 7.0], [8.0, 7.0]], mode: pingpong}
  - {type: rectangle, width: 0.4, height: 0.4, speed: 0.3, waypoints: [[9.0, 1.0], [9.0, 4.0], [7.0, 4.0]],
     mode: loop, start_time_s: 5.0}
