talker:
  ros__parameters:
    topic: chatter
    rate_hz: fast
