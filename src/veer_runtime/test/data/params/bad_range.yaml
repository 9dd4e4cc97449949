talker:
  ros__parameters:
    rate_hz: 3.5
