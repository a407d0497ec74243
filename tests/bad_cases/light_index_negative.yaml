# Bad input: a negative light index.
lights:
  - index: -1
draws:
  - mesh: {sphere: {}}
