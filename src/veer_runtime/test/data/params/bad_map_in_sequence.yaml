talker:
  ros__parameters:
    points:
      - x: 1
        y: 2
