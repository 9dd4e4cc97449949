# Included by demo.launch.yaml: it must be given 'rate'.
launch:
  - arg: {name: rate}
  - set_env: {name: INNER, value: "1"}
  - node:
      pkg: veer_sim
      plugin: veer_sim::Simulator
      name: sim
      param: [{name: rate_hz, value: $(var rate)}]
