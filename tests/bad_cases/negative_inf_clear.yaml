# Bad input: -.inf in the clear colour.
clear: [0, 0, -.inf, 1]
draws:
  - mesh: {sphere: {}}
