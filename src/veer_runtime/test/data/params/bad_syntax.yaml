talker:
  ros__parameters:
    rate_hz: [1, 2
    topic: chatter
