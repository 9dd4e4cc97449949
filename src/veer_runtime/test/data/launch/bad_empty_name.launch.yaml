launch:
  - arg: {name: who, default: ""}
  - node: {pkg: veer_runtime, plugin: veer_demo::Talker, name: $(var who)}
