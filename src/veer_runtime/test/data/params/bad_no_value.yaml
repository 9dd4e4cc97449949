talker:
  ros__parameters:
    topic:
