# Ten robots in one room, one lane each, 1.5 m apart: the even ones drive +x, the odd ones
# -x, so that neighbours pass each other half way (each sees the others in its laser, and a
# robot that strays into the next lane can hit one). tests/load/test_load.py runs it over DDS.
name: ten_lanes
bounds: {xmin: 0.0, ymin: 0.0, xmax: 6.5, ymax: 15.0}
walls: true
robot: {profile: paper}
limits: {time_s: 60}
robots:
  - {name: robot1, start: {x: 1.5, y: 0.75, yaw: 0.0}, goal: {x: 5.0, y: 0.75}}
  - {name: robot2, start: {x: 5.0, y: 2.25, yaw: 3.14159}, goal: {x: 1.5, y: 2.25}}
  - {name: robot3, start: {x: 1.5, y: 3.75, yaw: 0.0}, goal: {x: 5.0, y: 3.75}}
  - {name: robot4, start: {x: 5.0, y: 5.25, yaw: 3.14159}, goal: {x: 1.5, y: 5.25}}
  - {name: robot5, start: {x: 1.5, y: 6.75, yaw: 0.0}, goal: {x: 5.0, y: 6.75}}
  - {name: robot6, start: {x: 5.0, y: 8.25, yaw: 3.14159}, goal: {x: 1.5, y: 8.25}}
  - {name: robot7, start: {x: 1.5, y: 9.75, yaw: 0.0}, goal: {x: 5.0, y: 9.75}}
  - {name: robot8, start: {x: 5.0, y: 11.25, yaw: 3.14159}, goal: {x: 1.5, y: 11.25}}
  - {name: robot9, start: {x: 1.5, y: 12.75, yaw: 0.0}, goal: {x: 5.0, y: 12.75}}
  - {name: robot10, start: {x: 5.0, y: 14.25, yaw: 3.14159}, goal: {x: 1.5, y: 14.25}}
