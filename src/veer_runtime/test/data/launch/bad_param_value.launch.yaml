launch:
  - node:
      pkg: veer_runtime
      plugin: veer_demo::Talker
      name: talker
      param:
        - name: points
          value: [1, {x: 2}]
