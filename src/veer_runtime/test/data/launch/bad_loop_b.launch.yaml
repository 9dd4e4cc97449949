launch:
  - include: {file: "$(dirname)/bad_loop_a.launch.yaml"}
