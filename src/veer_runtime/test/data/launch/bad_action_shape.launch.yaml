launch:
  - node
