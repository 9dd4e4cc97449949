name: bad
robot:
  start: {x: 1.0, y: 3.0, yaw: 0.0}
goal: {x: 8.0, y: 3.0}
obstacles:
  - {type: circle, x: 5.0, y: 5.0, radius: -0.3}
