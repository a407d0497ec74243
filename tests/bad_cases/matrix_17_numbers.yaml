# Bad input: a 17-number matrix.
projection: {matrix: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}
draws:
  - mesh: {sphere: {}}
