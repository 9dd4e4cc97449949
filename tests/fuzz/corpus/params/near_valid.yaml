/**:
  ros__parameters:
    use_sim_time: true
    a: [1, 2, 3]
    s: "x"
/navigator:
  ros__parameters:
    nested: {b: 1.5, c: [a, b]}
    bad: [1, a]
