launch:
  - node: {pkg: a, plugin: b, name: c
  - arg: {name: x}
