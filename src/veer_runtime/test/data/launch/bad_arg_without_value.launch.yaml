launch:
  - arg: {name: rate, default: "1"}
  - arg: {name: world, description: "the world file"}
