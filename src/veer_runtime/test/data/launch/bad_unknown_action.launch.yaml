launch:
  - arg: {name: x, default: "1"}
  - group: {actions: []}
