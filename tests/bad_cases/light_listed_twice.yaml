# Bad input: light 0 given twice.
lights:
  - index: 0
  - index: 0
    diffuse: [1, 0, 0, 1]
draws:
  - mesh: {sphere: {}}
