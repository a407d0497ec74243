# Bad input: a depth range of one number.
depth_range: [0.5]
draws:
  - mesh: {sphere: {}}
