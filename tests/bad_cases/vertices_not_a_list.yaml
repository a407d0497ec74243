# Bad input: vertices given as one mapping.
draws:
  - vertices: {position: [0, 0, 0]}
