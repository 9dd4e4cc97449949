launch:
  - let: {name: x, value: "$(eval 1 + 1)"}
