talker:
  ros__parameters:
    rate_hz: 2.0
  remappings:
    chatter: talk
