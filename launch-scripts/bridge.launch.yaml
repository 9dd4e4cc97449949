# The Foxglove WebSocket bridge in a process of its own: every topic of the DDS graph for
# Foxglove, Lichtblick or the built-in page (http://127.0.0.1:8765/), clientPublish of goals
# and velocities, the nodes' parameters (docs/viewing.md). Included by the paper cases and
# robot.launch.yaml; alone: veer launch launch-scripts/bridge.launch.yaml
launch:
  - arg: {name: bridge_address, default: "127.0.0.1",
          description: "Address the bridge listens on (0.0.0.0 for every interface)."}
  - arg: {name: bridge_port, default: "8765",
          description: "WebSocket and HTTP port of the bridge (0: any free port, logged)."}
  - arg: {name: use_sim_time, default: "false",
          description: "Stamp and send time frames on /clock's time."}
  - node:
      pkg: veer_bridge
      plugin: veer_bridge::FoxgloveBridge
      name: foxglove_bridge
      param:
        - name: address
          value: $(var bridge_address)
        - name: port
          value: $(var bridge_port)
        - name: use_sim_time
          value: $(var use_sim_time)
