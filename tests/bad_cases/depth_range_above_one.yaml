# Bad input: a depth range past 1.
depth_range: [0, 1.5]
draws:
  - mesh: {sphere: {}}
