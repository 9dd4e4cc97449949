# The same demo with both components in one container process: messages move intra-process
# and still reach outside observers over DDS.
launch:
  - arg: {name: rate_hz, default: "2.0", description: "Messages per second of the talker."}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: demo_container
      namespace: ""
      composable_node:
        - pkg: veer_runtime
          plugin: veer_demo::Talker
          name: talker
          param:
            - from: $(dirname)/../params/demo.yaml
            - name: rate_hz
              value: $(var rate_hz)
        - pkg: veer_runtime
          plugin: veer_demo::Listener
          name: listener
