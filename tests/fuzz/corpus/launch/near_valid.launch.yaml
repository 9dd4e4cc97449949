launch:
  - arg: {name: world, default: "$(env HOME)/w.yaml"}
  - let: {name: x, value: "$(var world)"}
  - set_env: {name: FOO, value: bar}
  - node: {pkg: veer_sim, exec: sim, name: sim, param: [{name: world, value: "$(var x)"}]}
  - include: {file: "$(find-pkg-share veer)/fuzz.launch.yaml"}
