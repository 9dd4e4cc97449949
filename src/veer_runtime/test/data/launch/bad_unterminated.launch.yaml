launch:
  - arg: {name: rate, default: "1"}
  - let: {name: x, value: "$(var rate"}
