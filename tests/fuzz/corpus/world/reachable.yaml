# A goal 2 m ahead in an empty room: any controller gets there.
name: reachable
bounds: {xmin: 0.0, ymin: 0.0, xmax: 6.0, ymax: 4.0}
walls: true
robot:
  start: {x: 1.0, y: 2.0, yaw: 0.0}
goal: {x: 3.0, y: 2.0, xy_tolerance: 0.25}
limits: {time_s: 20}
