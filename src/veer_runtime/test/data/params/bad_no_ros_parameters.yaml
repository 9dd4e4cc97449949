talker:
  rate_hz: 2.0
