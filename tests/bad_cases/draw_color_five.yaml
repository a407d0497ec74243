# Bad input: a draw colour of five numbers.
draws:
  - mesh: {sphere: {}}
    color: [1, 1, 1, 1, 1]
