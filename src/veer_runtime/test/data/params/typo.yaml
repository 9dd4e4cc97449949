talker:
  ros__parameters:
    rate_hzz: 5.0
    topic: chatter
