# Bad input: a size of three numbers.
size: [64, 64, 64]
draws:
  - mesh: {sphere: {}}
