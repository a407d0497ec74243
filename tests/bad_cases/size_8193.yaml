# Bad input: a height of 8193.
size: [64, 8193]
draws:
  - mesh: {sphere: {}}
