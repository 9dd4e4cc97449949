launch:
  - node:
      pkg: veer_runtime
      plugin: veer_demo::Listener
      name: listener
      output: screen
