# Bad input: a clear colour of three numbers.
clear: [0, 0, 0]
draws:
  - mesh: {sphere: {}}
