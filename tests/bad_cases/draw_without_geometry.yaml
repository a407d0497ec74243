# Bad input: a draw with neither mesh nor vertices.
draws:
  - color: [1, 0, 0, 1]
