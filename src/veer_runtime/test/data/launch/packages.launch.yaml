launch:
  - node:
      pkg: veer_sim
      plugin: veer_sim::Simulator
      name: sim
      param:
        - name: world
          value: $(find-pkg-share veer_sim)/worlds/case1.yaml
