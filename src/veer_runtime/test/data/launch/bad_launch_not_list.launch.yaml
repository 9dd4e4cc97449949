launch:
  node: {pkg: a, plugin: b, name: c}
