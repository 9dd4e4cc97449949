talker:
  ros__parameters:
    values: [1, two, 3]
