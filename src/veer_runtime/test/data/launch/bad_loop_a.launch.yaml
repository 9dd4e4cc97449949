launch:
  - include: {file: "$(dirname)/bad_loop_b.launch.yaml"}
