launch:
  - include: {file: "$(dirname)/absent.launch.yaml"}
