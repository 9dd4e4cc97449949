world:
  size: [4.0, 4.0]
  obstacles:
    - {type: circle, center: [1, 1], radius: 0.2}
