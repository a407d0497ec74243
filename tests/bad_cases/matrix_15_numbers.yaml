# Bad input: a projection matrix one number short.
projection:
  matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]
draws:
  - mesh: {sphere: {}}
