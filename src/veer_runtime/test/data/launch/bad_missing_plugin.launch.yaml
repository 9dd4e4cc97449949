launch:
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: c
      composable_node:
        - pkg: veer_runtime
          name: talker
