# Bad input: a matrix element past the float range.
projection: {matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1e39]}
draws:
  - mesh: {sphere: {}}
