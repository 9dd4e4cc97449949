launch:
  - include:
      file: "$(dirname)/other.launch.yaml"
      arg: [{name: rate, value: "5"}, {name: speed, value: "1"}]
