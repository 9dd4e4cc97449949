launch:
  - let: {name: x, value: "$(var rate)"}
  - arg: {name: rate, default: "1"}
