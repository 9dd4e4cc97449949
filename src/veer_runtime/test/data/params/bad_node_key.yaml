/ns/talk er:
  ros__parameters:
    rate_hz: 2.0
