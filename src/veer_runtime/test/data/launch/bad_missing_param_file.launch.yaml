launch:
  - node:
      pkg: veer_runtime
      plugin: veer_demo::Talker
      name: talker
      param:
        - from: $(dirname)/absent.yaml
