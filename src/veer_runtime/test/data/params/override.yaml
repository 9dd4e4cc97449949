# Loaded after demo.yaml: its values win.
/talker:
  ros__parameters:
    rate_hz: 5
/**:
  ros__parameters:
    qos_depth: 1
